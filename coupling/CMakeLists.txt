# coupling: the scene builder and drivers that compose the fields a config names.
fsci_library(coupling DEPS fsci::core fsci::structure fsci::contact fsci::fluid)

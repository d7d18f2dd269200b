#pragma once
// `fsci bench coupling SCENE.yaml [--steps N] [--sweep KEY=v1,v2,...] [--out DIR]`: the scene
// once with every coupling algorithm and acceleration (monolithic; Dirichlet-Neumann serial
// with none, constant, aitken, iqn-ils, iqn-imvj; parallel with iqn-ils and iqn-imvj), each a
// child process; one table of iterations per step (mean, max), field solves per step, wall
// time of the time steps and its ratio to the monolithic run of the same sweep value, and the
// largest relative difference of the final monitor values from the monolithic run; failed
// runs are rows with their reason. Written to DIR/coupling-<scene>.csv and .md (default DIR:
// bench/results), with plots DIR/coupling-<scene>-residuals.png (residual against iteration
// in one step) and -iterations.png (iterations per step over time) drawn by
// scripts/plot_coupling_bench.py (matplotlib). --sweep repeats everything for each value of
// one config key (e.g. the added-mass study's structure density) and adds -sweep.png.
#include <string>
#include <vector>

namespace fsci::app {

extern const char* const kBenchCouplingHelp;

int bench_coupling(const std::vector<std::string>& args);

}  // namespace fsci::app

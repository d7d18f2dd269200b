#pragma once
// `fsci bench accuracy SCENE.yaml --vary KEY=V1,V2,... [--vary ...] [--zip] [--reference
// COLUMN=VALUE]... [--target COLUMN=TOL]... [--repeat N] [--output DIR]`: the scene over the
// product (or, with --zip, the pairing) of the varied config keys, every run a child process
// (BenchRunner.hpp: a failing run is a row with its reason); one table of cost (wall time, the
// minimum over --repeat; DOFs; Newton and coupling iterations; peak memory) and of the error of
// every monitored quantity against its reference (--reference, else the config's `reference:`
// block, else the finest run), observed orders and Richardson values along a mesh or time-step
// key, the Pareto front of error against cost, and one recommendation per --target. Written to
// DIR/accuracy-<scene>.csv, .md and .png (scripts/plot_accuracy_bench.py).
//
// Calling order: bench_accuracy(args) validates every option and every run's config (exit 1
// before anything runs), runs the study, prints and writes the table.
#include <string>
#include <vector>

namespace fsci::app {

extern const char* const kBenchAccuracyHelp;

int bench_accuracy(const std::vector<std::string>& args);

}  // namespace fsci::app

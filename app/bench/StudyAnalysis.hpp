#pragma once
// What a study's runs say about accuracy and cost: per monitored quantity the error of every
// run against a reference, the observed order along a refinement key (mesh level, cells, time
// step) with the Richardson-extrapolated value, the Pareto front of error against cost, and
// the cheapest run that meets an error target. Pure functions of the runs' numbers (no I/O).
//
//   std::vector<StudyRow> rows = ...;             // one per run (AccuracyBench.cpp fills them)
//   int finest = finest_run(rows);
//   QuantityStudy q = analyse_quantity(rows, "c_d", ref_value, ref_is_exact, refine_key);
//   int best = cheapest_meeting(rows, q, 1e-3);
#include <string>
#include <vector>

namespace fsci::app {

struct StudyRow {
  bool ok = false;
  std::vector<int> index;  // per varied key: which value
  double cost = 0;         // what "cheapest" and the Pareto front minimize (wall time or DOFs)
  double dofs = 0, steps = 0;
  double h = 0;           // along the refinement key (mesh size or time step); 0: none
  std::vector<double> q;  // final values of the quantities, in the study's quantity order
};

// The run with the most DOFs, then the most time steps, then the last such run; -1 if none ran.
int finest_run(const std::vector<StudyRow>& rows);

struct QuantityStudy {
  std::vector<double> error;       // relative (absolute when the reference is 0); NaN: no value
  std::vector<double> order;       // observed order at this run along the refinement key
  std::vector<double> richardson;  // extrapolated value from this run and the previous one
  std::vector<bool> pareto;        // on the front of (cost, |error|)
  int reference_run = -1;          // the run that is the reference (not exact), else -1
};

// Quantity `qi` of every row against `reference`. `exact`: the reference is a given value
// (command line, config), so the order comes from two successive errors,
//   p = ln(e_{i-1}/e_i) / ln(h_{i-1}/h_i);
// otherwise (the finest run) from three successive values (a constant refinement ratio r),
//   p = ln(|q_{i-1}-q_{i-2}| / |q_i-q_{i-1}|) / ln r,
// and the reference run itself is left off the Pareto front. Successive = rows that differ only
// in `refine_key` (-1: no orders), ordered by decreasing h. Richardson: q_i + (q_i -
// q_{i-1}) / (r^p - 1) with p from the three values ending at run i (never from the
// reference, which would only give the reference back), so it needs a third run.
QuantityStudy analyse_quantity(const std::vector<StudyRow>& rows, int qi, double reference,
                               bool exact, int refine_key, int reference_run);

// The cheapest ok run whose |error| <= tolerance (not the reference run itself), or -1.
int cheapest_meeting(const std::vector<StudyRow>& rows, const QuantityStudy& q, double tolerance);

}  // namespace fsci::app

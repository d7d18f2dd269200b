#include "app/bench/StudyAnalysis.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "coupling/SceneReference.hpp"

namespace fsci::app {

int finest_run(const std::vector<StudyRow>& rows) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    const StudyRow& r = rows[i];
    if (!r.ok) continue;
    if (best < 0 || r.dofs > rows[best].dofs ||
        (r.dofs == rows[best].dofs && r.steps >= rows[best].steps))
      best = i;
  }
  return best;
}

namespace {

// Runs that differ only in the refinement key, each list ordered coarse to fine.
std::vector<std::vector<int>> refinement_groups(const std::vector<StudyRow>& rows, int key) {
  std::map<std::vector<int>, std::vector<int>> groups;
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    if (!rows[i].ok || !(rows[i].h > 0)) continue;
    std::vector<int> others = rows[i].index;
    others[key] = -1;
    groups[others].push_back(i);
  }
  std::vector<std::vector<int>> out;
  for (auto& [k, g] : groups) {
    std::sort(g.begin(), g.end(), [&](int a, int b) { return rows[a].h > rows[b].h; });
    out.push_back(g);
  }
  return out;
}

}  // namespace

QuantityStudy analyse_quantity(const std::vector<StudyRow>& rows, int qi, double reference,
                               bool exact, int refine_key, int reference_run) {
  const size_t n = rows.size();
  QuantityStudy s;
  s.error.assign(n, NAN);
  s.order.assign(n, NAN);
  s.richardson.assign(n, NAN);
  s.pareto.assign(n, false);
  s.reference_run = exact ? -1 : reference_run;
  for (size_t i = 0; i < n; ++i)
    if (rows[i].ok && std::isfinite(rows[i].q[qi]))
      s.error[i] = coupling::reference_error(rows[i].q[qi], reference);

  if (refine_key >= 0) {
    for (const auto& g : refinement_groups(rows, refine_key)) {
      for (size_t k = 1; k < g.size(); ++k) {
        const int i = g[k], im = g[k - 1];
        const double r = rows[im].h / rows[i].h;
        if (!(r > 1)) continue;
        // From three successive values: needs no reference (and is what Richardson uses, so
        // that the extrapolation is not the reference given back).
        double p3 = NAN;
        if (k >= 2) {
          const int imm = g[k - 2];
          p3 = std::log(std::abs(rows[im].q[qi] - rows[imm].q[qi]) /
                        std::abs(rows[i].q[qi] - rows[im].q[qi])) /
               std::log(r);
        }
        const double p =
            exact ? std::log(std::abs(s.error[im]) / std::abs(s.error[i])) / std::log(r) : p3;
        if (std::isfinite(p)) s.order[i] = p;
        if (std::isfinite(p3) && p3 > 0) {
          const double qf = rows[i].q[qi], qc = rows[im].q[qi];
          s.richardson[i] = qf + (qf - qc) / (std::pow(r, p3) - 1);
        }
      }
    }
  }

  // Pareto: no other run is at most as costly and at most as wrong, and better in one.
  std::vector<int> cand;
  for (int i = 0; i < static_cast<int>(n); ++i)
    if (std::isfinite(s.error[i]) && (exact || i != reference_run)) cand.push_back(i);
  for (int i : cand) {
    bool dominated = false;
    for (int j : cand) {
      if (j == i) continue;
      const double ci = rows[i].cost, cj = rows[j].cost;
      const double ei = std::abs(s.error[i]), ej = std::abs(s.error[j]);
      if (cj <= ci && ej <= ei && (cj < ci || ej < ei)) {
        dominated = true;
        break;
      }
    }
    s.pareto[i] = !dominated;
  }
  return s;
}

int cheapest_meeting(const std::vector<StudyRow>& rows, const QuantityStudy& q, double tol) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(rows.size()); ++i)
    if (i != q.reference_run && std::isfinite(q.error[i]) && std::abs(q.error[i]) <= tol &&
        (best < 0 || rows[i].cost < rows[best].cost))
      best = i;
  return best;
}

}  // namespace fsci::app

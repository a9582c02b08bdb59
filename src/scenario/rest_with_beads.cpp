#include "erythro/scenario/rest_with_beads.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro {

void RestSearchOptions::validate() const {
  if (!(scan_step_um > 0) || !std::isfinite(scan_step_um))
    throw InputError("rest scan step", fmt::format("{} um", scan_step_um), "a length > 0");
  if (!(load_tolerance_pN > 0) || !std::isfinite(load_tolerance_pN))
    throw InputError("rest load tolerance", fmt::format("{} pN", load_tolerance_pN), "a force > 0");
  if (curve_points < 0) throw InputError("rest curve points", std::to_string(curve_points), "a count >= 0");
  if (max_minimisations < 1)
    throw InputError("rest search minimisations", std::to_string(max_minimisations), "a count >= 1");
  if (max_unbracketed < 1) throw InputError("rest search unbracketed steps", std::to_string(max_unbracketed), "a count >= 1");
  if (!(max_secant_jump_um > 0) || !std::isfinite(max_secant_jump_um))
    throw InputError("rest search secant jump", fmt::format("{} um", max_secant_jump_um), "a length > 0");
}

RestSearchResult find_rest_with_beads(const BeadRestState& start, const BeadRestSolver& solve, const RestSearchOptions& o) {
  o.validate();
  RestSearchResult r;
  double diverged_at = 0;
  auto solved = [&](double separation, const BeadRestState& from) {
    BeadRestState st = solve(separation, from);
    r.curve.push_back(st.point);
    ++r.minimisations;
    if (st.summary.termination == Termination::Diverged && !r.diverged) r.diverged = true, diverged_at = separation;
    return st;
  };
  auto load = [](const BeadRestState& s) { return s.point.load_pN; };
  auto closer = [&](const BeadRestState& p, const BeadRestState& q) -> const BeadRestState& {
    return std::abs(load(p)) < std::abs(load(q)) ? p : q;
  };

  const double s0 = start.point.separation_um;
  BeadRestState a = solved(s0, start);
  const BeadRestState first = a;
  const double dir = load(a) > 0 ? -1.0 : 1.0;  // stretched: bring the beads closer
  BeadRestState b = solved(s0 + dir * o.scan_step_um, a);
  // Secant steps on L(S) (at most max_secant_jump_um per step while unbracketed), keeping the
  // last two points; a bracket, once found, is kept (Illinois) so the iteration cannot leave it.
  BeadRestState best = closer(a, b);
  r.bracketed = (load(a) > 0) != (load(b) > 0);
  int side = 0, unbracketed = 0;
  for (int it = 0; !r.diverged && std::abs(load(best)) > o.load_tolerance_pN; ++it) {
    if (it >= o.max_minimisations || (!r.bracketed && ++unbracketed > o.max_unbracketed)) {
      r.failure = fmt::format("no unloaded separation found in {} minimisations: the load did not {} (best {:.4g} pN at {:.4f} um)",
                              r.minimisations, r.bracketed ? "fall below the tolerance" : "change sign", load(best),
                              best.point.separation_um);
      break;
    }
    const double sa = a.point.separation_um, sb = b.point.separation_um;
    double la = load(a), lb = load(b);
    if (r.bracketed && side == -1) la *= 0.5;
    if (r.bracketed && side == +1) lb *= 0.5;
    double sc = lb != la ? sb - lb * (sb - sa) / (lb - la) : sb + dir * o.scan_step_um;
    if (!r.bracketed) sc = std::clamp(sc, sb - o.max_secant_jump_um, sb + o.max_secant_jump_um);
    if (r.bracketed && std::abs(sb - sa) < 1e-7) {  // the load jumps across zero: no state carries none
      r.failure = fmt::format("no unloaded separation found: the load jumps from {:.4g} to {:.4g} pN at {:.6f} um", load(a),
                              load(b), sb);
      break;
    }
    const BeadRestState& near = std::abs(sc - sa) < std::abs(sc - sb) ? a : b;
    BeadRestState c;
    try {
      c = solved(sc, near);
    } catch (const InputError&) {  // the next separation cannot be taken (a bead through the cell)
      r.failure = fmt::format("no unloaded separation found: the load stayed {} (best {:.4g} pN at {:.4f} um) until the "
                              "next separation, {:.4f} um, would put a bead through the cell",
                              load(best) > 0 ? "positive (the cell pulls the beads in)" : "negative", load(best),
                              best.point.separation_um, sc);
      break;
    }
    if (r.bracketed) {
      if ((load(c) > 0) == (load(b) > 0)) {
        b = std::move(c);
        side = -1;  // a retained: halve its weight next time
      } else {
        a = std::move(c);
        side = +1;
      }
    } else {
      r.bracketed = (load(c) > 0) != (load(b) > 0);
      a = std::move(b);
      b = std::move(c);
    }
    const BeadRestState& cand = closer(a, b);
    if (std::abs(load(cand)) < std::abs(load(best))) best = cand;
  }
  if (r.diverged)
    r.failure = fmt::format("no unloaded separation found: the minimisation at {:.4f} um diverged", diverged_at);
  r.found = r.failure.empty();
  if (!r.found && !r.bracketed) best = first;
  r.best = std::move(best);
  // A few separations either side of the result, for the energy curve (thesis Fig. 6.3).
  const int search = r.minimisations;
  for (const double side_dir : {-1.0, 1.0}) {
    BeadRestState from = r.best;
    for (int k = 1; k <= o.curve_points && r.found && !r.diverged; ++k)
      from = solved(r.best.point.separation_um + side_dir * k * o.scan_step_um, from);
  }
  r.curve_minimisations = r.minimisations - search;
  std::sort(r.curve.begin(), r.curve.end(),
            [](const RestWithBeadsPoint& p, const RestWithBeadsPoint& q) { return p.separation_um < q.separation_um; });
  return r;
}

}  // namespace erythro

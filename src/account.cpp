/* ----------------------------------------------------------------------
   MAGI-SPH: the scene's cost account (see account.h).
------------------------------------------------------------------------- */

#include "account.h"

#include "activity/activity.h"
#include "atom.h"
#include "pair_magi.h"
#include "timer.h"

using namespace LAMMPS_NS;

MagiAccount MagiAccount::collect(LAMMPS *lmp, const PairMagi &pair, const MagiActivity *act, bigint updates,
                                 bigint skipped, bigint near_builds0)
{
  bigint loc[5] = {pair.pairs_computed(), pair.pairs_skipped(), updates, skipped,
                   static_cast<bigint>(act ? act->near_atoms() : 0)},
         all[5];
  MPI_Allreduce(loc, all, 5, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  MagiAccount a;
  a.v[PAIRS] = static_cast<double>(all[0]);
  a.v[PAIRS_SKIPPED] = static_cast<double>(all[1]);
  a.v[UPDATES] = static_cast<double>(all[2] - all[3]);
  a.v[UPDATES_SKIPPED] = static_cast<double>(all[3]);
  a.v[ACTIVE] = static_cast<double>(act ? act->count_active() : lmp->atom->natoms);
  a.v[NEAR_ATOMS] = static_cast<double>(all[4]);
  a.v[NEAR_BUILDS] = static_cast<double>(act ? act->near_builds() - near_builds0 : 0);
  const Timer::ttype timers[6] = {Timer::TOTAL, Timer::PAIR, Timer::NEIGH, Timer::COMM, Timer::MODIFY, Timer::OUTPUT};
  for (int k = 0; k < 6; k++) a.v[TIME + k] = lmp->timer->get_wall(timers[k]);
  return a;
}

std::string MagiAccount::text(const std::string &scene, const MagiActivity *act, bigint natoms) const
{
  auto pct = [](double x, double y) { return y > 0.0 ? 100.0 * x / y : 0.0; };
  auto big = [](double x) { return static_cast<bigint>(x); };
  std::string out = "fix magi/leapfrog: scene account of this run\n" + scene;
  if (act) {
    const auto &s = act->settings();
    out += fmt::format("  activity: on, vref ({} {} {}), threshold {}{}\n", s.vref[0], s.vref[1], s.vref[2],
                       s.threshold, s.threshold > 0.0 ? " (not exact)" : " (exact)");
    if (s.near)
      out += fmt::format("  neighbor lists: near the active set, {} of {} atoms listed now; {} builds\n",
                         big(v[NEAR_ATOMS]), natoms, big(v[NEAR_BUILDS]));
  } else
    out += "  activity: off\n";
  out += fmt::format("  pair interactions (neighbor-list pairs): {} computed, {} skipped ({:.1f} %)\n", big(v[PAIRS]),
                     big(v[PAIRS_SKIPPED]), pct(v[PAIRS_SKIPPED], v[PAIRS] + v[PAIRS_SKIPPED]));
  out += fmt::format("  atom updates: {} done, {} skipped ({:.1f} %); active now {} of {}\n", big(v[UPDATES]),
                     big(v[UPDATES_SKIPPED]), pct(v[UPDATES_SKIPPED], v[UPDATES] + v[UPDATES_SKIPPED]),
                     big(v[ACTIVE]), natoms);
  const double total = v[TIME];
  if (total > 0.0) {
    const double rest = total - v[PAIR] - v[NEIGH] - v[COMM] - v[MODIFY] - v[OUTPUT];
    out += fmt::format("  time: pair {:.1f} %, neighbor {:.1f} %, comm {:.1f} %, integrate and fixes "
                       "{:.1f} %, output {:.1f} %, other {:.1f} % of {:.4g} s\n",
                       pct(v[PAIR], total), pct(v[NEIGH], total), pct(v[COMM], total), pct(v[MODIFY], total),
                       pct(v[OUTPUT], total), pct(rest, total), total);
  }
  return out;
}

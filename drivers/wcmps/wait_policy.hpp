#pragma once
// How long an idle OpenMP thread of `wcmps run` spins before it sleeps (docs/benchmarks.md, "A
// loaded machine"). libgomp spins 300,000 times by default, which on a shared machine burns the
// time slice a descheduled team mate needs and keeps spinning in the pool after the thread
// governor has moved the run to fewer threads. libgomp reads its settings once, when it is loaded,
// so the driver sets GOMP_SPINCOUNT and starts itself again before anything else happens.

namespace wcmps::cli {

/// The spin count the driver gives libgomp when the user has set neither OMP_WAIT_POLICY nor
/// GOMP_SPINCOUNT.
inline constexpr const char* default_spin_count = "3000";

/// For `run`: where neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set, sets GOMP_SPINCOUNT to
/// default_spin_count and executes the driver again with the same arguments (the same process);
/// returns only where nothing needed doing or the new start failed (then the run goes on as it is).
void apply_wait_policy(int argc, char** argv);

/// What the OpenMP runtime was given, for the log and resolved_scene.json: "GOMP_SPINCOUNT=3000
/// (wcmps's default)", "OMP_WAIT_POLICY=passive (set by the user)", ...
const char* wait_policy_description();

}  // namespace wcmps::cli

#pragma once
// Internal: every range a problem file's field or a flag is checked against, each with the
// reason for its ends. The option structs' validate() methods, the problem-file parser and
// the command line all check against these (README, "Limits", lists them).

#include "schema.hpp"
#include "gaitcycle/basin.hpp"

namespace gaitcycle::limits {

using schema::above;
using schema::at_least;
using schema::closed;
using schema::from_below;
using schema::integers;

// --- integrator ---------------------------------------------------------------------
// Relative accuracy finer than ~5 units of double rounding (eps = 2.2e-16) cannot be met:
// each Dormand-Prince step's own error estimate carries rounding of that size, so the step
// size collapses and the phase never ends (rel_tol = abs_tol = 1e-25 looped forever).
inline constexpr double kFinestTolerance = 1e-15;
inline constexpr schema::RealRule kRelTol = from_below(
    kFinestTolerance, 1.0,
    "finer than 1e-15, a few units of double rounding, cannot be met; 1 is a 100% error");
// The states are O(0.01-4) (dimensionless); near a component's zero crossing only abs_tol
// bounds the error, and rounding there is ~1e-16.
inline constexpr schema::RealRule kAbsTol = from_below(
    kFinestTolerance, 1.0,
    "finer than 1e-15 cannot be met where a state crosses zero, as double rounding of the "
    "O(1) states is ~1e-16; 1 is an error the size of the leg");
inline constexpr schema::RealRule kMaxPhaseTime =
    above(0.0, "a phase longer than this without an event is a fall");
inline constexpr schema::RealRule kInitialDt = above(0.0, "the first trial step");
inline constexpr schema::RealRule kMaxDt = at_least(0.0, "0: no bound");
// Samples closer than this resolve nothing the integrator does, and keep the sampling
// loop's counter exact for phases up to 9e6 time units.
inline constexpr double kFinestOutputDt = 1e-9;
inline constexpr schema::RealRule kOutputDt =
    at_least(0.0, "0: every accepted step; else at least 1e-9");
// Integrator steps per phase (default 1e6). The built-in walkers take ~3000 steps per time unit at the
// finest tolerance (1e-15) and the stiffest accepted leg (a = 0.99), ~9e4 for a whole
// 30-unit phase (measured): 1e6 leaves 10x margin and bounds a phase to a few seconds, so
// a run that would crawl stops with a message instead.
inline constexpr schema::IntRule kMaxSteps =
    integers(1, 100000000, "integrator steps per phase; 1e8 steps take minutes");

// --- newton ---------------------------------------------------------------------------
inline constexpr schema::IntRule kNewtonIterations = integers(
    1, 1000, "from inside a basin Newton converges in under 10; each costs a step simulation");
// max |P(x) - x| of states O(0.1-1) is itself rounded to ~1e-16.
inline constexpr schema::RealRule kNewtonTolerance = from_below(
    kFinestTolerance, 1.0, "below 1e-15 the step map's own rounding, no iterate meets it");
inline constexpr schema::IntRule kNewtonHalvings =
    integers(0, 60, "a step halved 60 times is 1e-18 of itself");

// --- shooting -------------------------------------------------------------------------
inline constexpr schema::IntRule kSegments = integers(1, 1000, "segments per phase");
inline constexpr schema::RealRule kMinPhaseDuration = above(0.0, "a lower bound on every phase");
inline constexpr schema::RealRule kMaxPhaseDuration =
    at_least(0.0, "0: the integrator's max_phase_time");
inline constexpr schema::RealRule kVerifyTolerance =
    from_below(kFinestTolerance, 1.0, "below 1e-15 the event simulation's own rounding");
inline constexpr schema::RealRule kReferencePeriod = above(0.0, "a step period");
inline constexpr schema::RealRule kReferenceWeight = above(0.0, "the pull's weight");
// Ipopt's integer options are its 32-bit Index.
inline constexpr schema::IntRule kIpoptInteger =
    integers(-2147483648LL, 2147483647LL, "Ipopt's integer options are 32-bit");
// A shooting solve takes milliseconds (README, Benchmarks), the slowest accepted one
// measured 2.3 s (compass, a = 0.99); this bounds a pathological one. Ipopt's max_cpu_time
// option, enforced by gaitcycle as wall-clock seconds per Ipopt run (shooting_solver.cpp:
// Ipopt 3.11 would count a kept application's from its first run).
inline constexpr double kIpoptMaxCpuSeconds = 60.0;
// Capped where the deadline (steady clock, int64 nanoseconds: 9.2e9 s from boot) still fits.
inline constexpr schema::RealRule kIpoptTimeLimit = {
    0.0, 1e9, true, false, "wall-clock seconds per solve; 1e9 s is 31 years, the clock holds 9.2e9 s"};

// --- search ---------------------------------------------------------------------------
// 64 starts find every single-swing gait of the sweep reference; a start costs ~5-10 ms.
inline constexpr schema::IntRule kSearchStarts =
    integers(1, 10000, "64 find every gait of the sweep reference; 10000 take minutes");
// 0: as many threads as the hardware runs at once.
inline constexpr schema::IntRule kSearchThreads = integers(0, 1024, "0 for the hardware's count");
inline constexpr schema::IntRule kLocalEvaluations =
    integers(1, 10000, "BOBYQA converges in 100-200 on the 3-dimensional search regions");
inline constexpr schema::IntRule kGlobalEvaluations =
    integers(1, 1000000, "MLSL/CRS2 budget; 1e6 step evaluations take about a minute");
inline constexpr schema::IntRule kSeed = integers(0, 4294967295LL, "an unsigned 32-bit seed");
inline constexpr schema::RealRule kCandidateDefect = above(0.0, "max |P(x) - x| to polish");
inline constexpr schema::RealRule kDuplicateTolerance = above(0.0, "max-norm distance");
// search.max_seconds (default 600: the default search takes 0.2-2 s) and
// continuation.max_seconds (default 3600: a shipped branch takes under a second).
inline constexpr schema::RealRule kMaxSeconds = above(0.0, "wall-clock seconds");

// --- basin ----------------------------------------------------------------------------
inline constexpr schema::IntRule kBasinSteps =
    integers(1, BasinSpec::kMaxSteps, "steps walked from each start");
inline constexpr schema::RealRule kBasinTolerance = above(0.0, "max-norm distance to the fixed point");
// A typo guard: more threads than this would only oversubscribe any machine we run on.
inline constexpr schema::IntRule kBasinThreads =
    integers(1, 1024, "more would only oversubscribe the machine");

// --- ivp ------------------------------------------------------------------------------
inline constexpr schema::IntRule kIvpEvents =
    integers(1, 100000, "the paper walks 50; 1e5 events take a few seconds");
inline constexpr schema::RealRule kIvpPeriod = above(0.0, "a period guess");

// --- continuation ---------------------------------------------------------------------
inline constexpr schema::RealRule kContinuationStep = above(0.0, "a step along the branch");
inline constexpr schema::IntRule kMaxPoints =
    integers(2, 100000, "a point takes 0.1-10 ms; 1e5 points take minutes");
inline constexpr schema::IntRule kCorrectorIterations = integers(1, 100, "per corrector solve");
inline constexpr schema::RealRule kContinuationTolerance =
    from_below(kFinestTolerance, 1.0, "below 1e-15 the step map's own rounding");
inline constexpr schema::IntRule kCycleSteps =
    integers(1, 64, "steps per cycle; the cascade's period 64 is already past chaos");

// --- command line ---------------------------------------------------------------------
// A step of the built-in walkers takes 20-60 us: 1e5 steps take a few seconds; longer
// walks are a question for `gaitcycle basin`.
inline constexpr schema::IntRule kSimulateSteps =
    integers(1, 100000, "1e5 steps take a few seconds");
// --out of a walk keeps every row in memory: ~130 bytes of CSV each.
inline constexpr long kMaxTrajectoryRows = 2000000;
// A picture of more steps than this is a blur of curves (and a GIF of minutes).
inline constexpr schema::IntRule kPlotSteps = integers(1, 200, "steps drawn in one picture");
inline constexpr schema::RealRule kPeriodFlag = above(0.0, "a step period");

}  // namespace gaitcycle::limits

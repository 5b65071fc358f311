// Particle (droplet) hydraulic erosion after Beyer 2015, "Implementation of a method for hydraulic
// erosion" (the model of Sebastian Lague's Hydraulic-Erosion), in world units so that the result does not
// depend on the resolution. docs/erosion.md has the full description.
//
// Model (per droplet; one step moves the droplet one sample spacing `s` along its direction):
//   grad     = bilinear gradient of the terrain in metres per metre
//   dir      = normalise(dir * I - grad * (1 - I)),         I = inertia^(s / L)
//   drop     = height(old) - height(new)                    (metres, > 0 downhill)
//   speed^2  = max(0, speed^2 + gravity * drop / L)         (never the sqrt of a negative number)
//   C        = max(capacity * (drop / s) * speed * water, minCapacity) * L^3          [m^3]
//   uphill (drop < 0):  deposit min(-drop * F, sediment)     (fills the pit behind it)
//   sediment > C:       deposit (sediment - C) * D,         D = 1 - (1 - depositSpeed)^(s / L)
//   turned back (dir . previous dir < 0): no erosion on this step (the deposits above still apply)
//   otherwise:          erode min((C - sediment) * E, drop * F),   E = 1 - (1 - erodeSpeed)^(s / L),
//                       spread over a disc of radiusMetres (weights 1 - r / radius, normalised)
//   water   *= (1 - evaporation)^(s / L)
// with L = kReferenceStepMetres (10 m) and F = min(L^2, s^2 / wmax) [m^2], wmax the largest weight a node
// gets (the brush centre; for a brush clipped at the edge the worst case, a quadrant): no node moves by
// more than the drop (Lague's clamp). Without the s^2 / wmax term a footprint under L^2 (a brush below
// ~L at fine spacings) moved its centre by up to (L / s)^2 x the drop, and pits and spikes fed each other.
// Turn-back rule: a droplet whose new direction opposes its previous one has overshot the bottom of a pit
// or trough and is swinging in a hollow with no outlet, where water pools; it does not erode on that step.
// Without it (the speed update has no friction) a droplet trapped in a pit rocked between two positions
// with the same nearest node for its whole life, eroding more on the way down than it refilled on the way
// up, and dug the pit without bound (brushes of 1.5..3 samples at 3 m spacing).
// The rates are "per 10 m of path", so at 10 m spacing the model is
// Lague's with heights in metres; at other spacings each step applies the same change per metre of path.
// A droplet lives for maxLifetime metres of path (round(maxLifetime / s) steps) and erodes and deposits
// with the brush around its nearest node; when the brush is below one sample (radius < spacing) it
// erodes and deposits bilinearly in the four nodes around it (deposits as in Lague's code; erosion too, so
// that a droplet rocking in a pit puts back where it took instead of digging its nearest node). (Deposits
// must keep the world-size footprint: four-node deposits under a wide brush grow cell-size spikes at fine
// spacings.)
// Sediment still carried when it dies is lost ("suspended" in the report, as in Lague's code); sediment
// carried over the edge is "carriedOff".
//
// Non-finite input: a droplet that reads a NaN/inf cell (or whose position/direction becomes non-finite)
// stops at once; its sediment is counted as suspended. A brush reaching such a cell adds to or subtracts
// from it, which leaves it NaN/inf: non-finite cells never spread. Masks are 0 there.
//
// Determinism: droplet start positions come from a counter-based hash of (seed, droplet index). Droplets
// run in batches of kBatch; within a batch they are bucketed by start tile (tiles of a size derived from
// the droplet's maximum reach, never from the thread count) and tiles run in four colour phases (2 x 2
// checkerboard), so tiles running concurrently are at least one tile apart and cannot touch the same
// cells. Each tile runs its droplets in index order, four in flight: each step all four read the map and
// compute, then write in lane order (a fixed order; a finished droplet's lane takes the next droplet).
// Result: bit-identical for any thread count. Maps and report totals are summed in a fixed order.
//
// Memory: no full-size scratch map. The erosion/deposition masks, when asked for, hold the input height
// during the run (net change is taken at the end). Per batch: O(kBatch) droplet indices and per-tile
// totals; the brush is a few hundred floats.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/erosion/param_info.hpp"
#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"

namespace orogen::erosion {

// The path length the per-step rates (inertia, erodeSpeed, depositSpeed, evaporation, gravity) refer to.
inline constexpr double kReferenceStepMetres = 10.0;

struct HydraulicParams {
  double dropletsPerKm2 = 10000.0;  // ~1 droplet per sample at 1025^2 on 10 km (see dropletsPerKm2FromPerPixel)
  double radiusMetres = 30.0;       // erosion brush radius (at least the nearest node is used)
  double inertia = 0.05;            // per 10 m: 0 = follows the slope at once, 1 = never turns
  double capacity = 4.0;            // sediment capacity factor
  double minCapacity = 0.01;        // floor of capacity * slope * speed * water
  double erodeSpeed = 0.3;          // fraction of the free capacity taken per 10 m
  double depositSpeed = 0.3;        // fraction of the excess sediment dropped per 10 m
  double evaporation = 0.01;        // fraction of the water lost per 10 m
  double gravity = 4.0;             // speed^2 gained per 10 m of drop
  double maxLifetime = 300.0;       // path length in metres a droplet lives (30 steps at 10 m)
  double initialWater = 1.0;
  double initialSpeed = 1.0;
  std::uint64_t seed = 1;
};

// Optional outputs, each already allocated at the height's size (else ignored), filled with 0..1 by the
// fixed transfers of port_scale.hpp (world units: nothing depends on the map's maximum or size):
//   flow:       flowPort(A, 100 m², 1 km²), A = F / (droplets per m² x initial water) in m², F = sum over
//               droplet steps of the droplet's water at its nearest node (where water ran);
//   erosion:    max(0, input - output) in metres / 100 m, clamped (net material removed);
//   deposition: max(0, output - input) in metres / 40 m, clamped (net material added).
// Each is per sample, so the masks do not depend on the thread count. An all-zero quantity gives an
// all-zero mask.
struct HydraulicMaps {
  Heightmap* flow = nullptr;
  Heightmap* erosion = nullptr;
  Heightmap* deposition = nullptr;
};

// Material volumes in m^3 (normalised height x maxHeightMetres x spacing^2, summed).
// eroded == deposited + carriedOff + suspended up to float rounding of the per-step amounts.
struct HydraulicReport {
  double eroded = 0;      // taken from the terrain by droplets
  double deposited = 0;   // put back onto the terrain
  double carriedOff = 0;  // in droplets that left over the edge
  double suspended = 0;   // in droplets when they died (lifetime over, stopped, or hit a non-finite cell)
  std::uint64_t droplets = 0;
};

// Droplet count for a density: round(dropletsPerKm2 * area in km^2), area = sizeMetres x depthMetres.
std::uint64_t dropletCount(const HydraulicParams& p, const Heightmap& height);
// Converts "droplets per sample" (Lague's iterations / mapSize^2) to a density for this map's spacing.
double dropletsPerKm2FromPerPixel(double dropletsPerPixel, const Heightmap& height);

// The speed update: sqrt(max(0, speed^2 + gain)), gain = gravity * drop / L (negative climbing); never the
// square root of a negative number (a droplet that climbs out of its kinetic energy stops at speed 0).
inline float dropletSpeedAfter(float speed, float gain) {
  const float v2 = speed * speed + gain;
  return std::sqrt(v2 > 0.0f ? v2 : 0.0f);
}

// Erodes `height` in place. Errors: Usage for out-of-range parameters (HydraulicParamSpec), Cancelled.
// On cancel `height` is partly eroded and the maps are unspecified.
Result<HydraulicReport> hydraulic(const HydraulicParams& p, Heightmap& height, const HydraulicMaps& maps,
                                  RowRunner& rows);

// Parameter table for the node wrapper's ParamSpec (key, unit, range, default, help), in HydraulicParams'
// order (checkParams validates by position): the keys are the hydraulic node's, which finds each row by key.
// The defaults equal HydraulicParams{}; `seed` is an integer parameter in [0, 2^32).
inline constexpr ErosionParamInfo kHydraulicParamInfo[] = {
    {"droplets", "1/km²", 0.0, 1.0e6, 10000.0,
     "Droplets per square kilometre (10,000 ≈ one per sample at 1025² on 10 km); more = deeper erosion"},
    {"radius", "m", 0.0, 1000.0, 30.0, "Radius of the erosion brush; larger = wider, smoother channels"},
    {"inertia", "", 0.0, 1.0, 0.05, "Per 10 m: how much a droplet keeps its direction (0 = straight downhill)"},
    {"capacity", "", 0.0, 64.0, 4.0, "Sediment a droplet can carry per unit of slope × speed × water"},
    {"min_capacity", "", 0.0, 1.0, 0.01, "Least capacity, so droplets on flat ground still carry a little"},
    {"erode_speed", "", 0.0, 1.0, 0.3, "Per 10 m: fraction of the free capacity taken from the ground"},
    {"deposit_speed", "", 0.0, 1.0, 0.3, "Per 10 m: fraction of the excess sediment dropped"},
    {"evaporation", "", 0.0, 1.0, 0.01, "Per 10 m: fraction of the water that evaporates"},
    {"gravity", "", 0.0, 100.0, 4.0, "Speed² a droplet gains per 10 m of drop (and loses climbing)"},
    {"lifetime", "m", 0.0, 100000.0, 300.0, "Path length a droplet lives before it vanishes"},
    {"initial_water", "", 0.001, 100.0, 1.0, "Water a droplet starts with"},
    {"initial_speed", "", 0.0, 100.0, 1.0, "Speed a droplet starts with"},
    {"seed", "", 0.0, 4294967295.0, 1.0, "Random seed of the droplet start positions"},
};

}  // namespace orogen::erosion

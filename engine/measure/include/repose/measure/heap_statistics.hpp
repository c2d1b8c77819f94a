// Observables of a state besides the angles: sizes of the kernels, of the heap, of the fill.
#pragma once
#include "repose/measure/envelope.hpp"
#include "repose/measure/state_file.hpp"

namespace repose::measure {

// Median over clumps of the diameter of the smallest sphere about the centre of mass that holds
// the clump: the kernel's length, the scale for "a heap at least two kernels high".
double median_kernel_size(const ParticleState& s);

// Median sphere diameter: for multi-sphere kernels built along their length, about the kernel's
// thickness (the height of a kernel lying flat on the floor).
double median_sphere_diameter(const ParticleState& s);

// Highest sphere top above the floor.
double heap_height(const ParticleState& s, double floor_z);

// Radius at which the azimuth-averaged profile, smoothed by `smoothing` (m) and followed outward
// from its crest, first drops below `threshold` above the floor; linear between bin centres.
// Throws MeasurementError if it never does.
double base_radius(const Profile& radial, double threshold, double smoothing);

// Mass fraction of clumps whose centre of mass lies beyond x = baffle_x on the side sign (+1:
// x > baffle_x).
double discharged_fraction(const ParticleState& s, double baffle_x, int sign);

double total_mass(const ParticleState& s);

}  // namespace repose::measure

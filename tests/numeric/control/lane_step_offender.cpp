// A translation unit the lane-step symbol check (lane_step_symbols.cmake) must refuse: a weak
// definition of an inline function that something calls out of line, as a header's inline
// function used but not inlined by a lane-step object would be.
[[gnu::noinline]] inline double ppfxt_lane_offender_twice(double x) { return 2 * x; }
double ppfxt_lane_offender_use(double x);
double ppfxt_lane_offender_use(double x) { return ppfxt_lane_offender_twice(x) + 1; }

// Prints the clock and every predeclared frame identifier, 20 digits each,
// for values.test to compare with POV-Ray's.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#debug concat("clock=", str(clock, 0, 20), " clock_delta=", str(clock_delta, 0, 20), "\n")
#debug concat("clock_on=", str(clock_on, 0, 0), " frame_number=", str(frame_number, 0, 3), "\n")
#debug concat("initial_frame=", str(initial_frame, 0, 3), " final_frame=", str(final_frame, 0, 3), "\n")
#debug concat("initial_clock=", str(initial_clock, 0, 20), "\n")
#debug concat("final_clock=", str(final_clock, 0, 20), "\n")
camera { location -3 * z look_at 0 }
sphere { 0, 1 pigment { rgb 1 } }

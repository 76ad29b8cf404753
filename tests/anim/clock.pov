// An animated scene whose every frame depends on the clock and on each
// predeclared frame identifier (frames.test renders frames 1..4 with
// POV-Ray and snell and compares each).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <4, 6, -5> rgb 1 }
plane { y, 0 pigment { rgb <0.6, 0.6, 0.5> } }
// the ball rolls along x with the clock
sphere { <-2 + 4 * clock, 0.7, 0>, 0.7
	pigment { rgb <1, frame_number / final_frame, 0.2> }
	finish { phong 0.6 } }
// a box turned by clock_delta per frame past the first
box { -0.5, 0.5
	rotate y * 90 * clock_delta * (frame_number - initial_frame)
	translate <0, 0.5, 1.5 + final_clock - initial_clock>
	pigment { rgb <0.2, 0.4, 1> } }
#if (clock_on)
	cylinder { <-3, 0, 2.5>, <-3, 2 * clock + 0.2, 2.5>, 0.3 pigment { rgb <0.2, 1, 0.3> } }
#end

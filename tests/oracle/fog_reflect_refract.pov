// Tests: fog on reflected and refracted rays: a mirror sees fog along its reflections, a solid glass sphere has none inside, a hollow one keeps it.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0.3, 1.7, -6.2> look_at <0, 0.9, 0> right x*4/3 }
light_source { <-5, 9, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.7> }
fog { distance 5.3 rgb <0.85, 0.8, 0.75> }
plane { y, -0.013 pigment { checker rgb 0.9 rgb 0.2 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <0, 1, 1.3>, 1 pigment { rgb 0.1 } finish { reflection 0.8 } }
sphere { <-2.1, 1.1, -0.9>, 1.1 pigment { rgbf <0.9, 1, 0.95, 0.9> } interior { ior 1.4 } }
sphere { <2.1, 1.1, -0.9>, 1.1 pigment { rgbf <0.9, 1, 0.95, 0.9> } interior { ior 1.4 } hollow }
sphere { <-2.7, 1.3, 9.1>, 1.3 pigment { rgb <0.3, 0.4, 0.9> } }
box { <0.7, 0, 4.1>, <2.1, 2.4, 5.3> pigment { rgb <0.8, 0.7, 0.2> } }

// Hard case: a sphere of radius 1e5 used as the ground (its top at y = 0), with ordinary objects on it;
// hit points on it are computed from roots near 1e5, so precision decides acne and the horizon.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.6, 0> angle 55 }
background { rgb <0.5, 0.65, 0.9> }
light_source { <-4, 7, -5> rgb 1 }
sphere { <0, -1e5, 0>, 1e5 pigment { checker rgb 0.9 rgb 0.3 scale 0.5 } }
sphere { <-0.8, 0.6, 0>, 0.6 pigment { rgb <0.9, 0.3, 0.1> } }
sphere { < 0.9, 0.4, -0.6>, 0.4 pigment { rgb <0.2, 0.5, 0.9> } finish { reflection 0.4 } }

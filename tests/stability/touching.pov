// Hard case: spheres touching each other and the floor exactly (tangent contacts), the places where
// shadow and self-intersection tolerances decide between lit, shadowed and acne.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.2, 2.2, -7.5> look_at <0, 1.3, 0> angle 45 }
light_source { <-3, 5, -2.5> rgb 1 }
light_source { <4, 1.2, -3> rgb 0.3 }
sphere { <-1, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.2> } }
sphere { < 1, 1, 0>, 1 pigment { rgb <0.2, 0.5, 0.9> } finish { reflection 0.3 } }
sphere { < 0, 1 + sqrt(3), 0>, 1 pigment { rgb <0.3, 0.8, 0.3> } }
sphere { < 0, 0.5, -1.5>, 0.5 pigment { rgb 0.9 } }
plane { y, 0 pigment { rgb 0.8 } }

// Tests: parallel light with point_at: constant direction, shadows are parallel projections, objects beyond the light plane cast none.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <-0.6, 5.3, -8.4> look_at <-0.5, 1.0, 0> }
// The plane through the light perpendicular to its direction cuts the scene.
light_source { <-1.2, 1.8, -0.5> rgb 1 parallel point_at <1.1, -1.2, 0.9> }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.6, 0.3> } }
sphere { <1.9, 0.5, 1.1>, 0.5 pigment { rgb <0.3, 0.6, 0.9> } }
// Beyond the light's plane: must not shadow the floor.
sphere { <-3.6, 3.2, -2.4>, 0.5 pigment { rgb <0.2, 0.9, 0.2> } }
plane { y, 0 pigment { rgb 0.85 } }

// Tests: projected_through: a light reaches only points whose shadow ray crosses the object before the light (a CSG with a hole, moved with the light), a shadowless one, an area light through a box, and blockers beyond the object casting no shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6.3, -6.9> look_at <0, 0, 0.4> }
light_source { <0, 9, -5> rgb 0.2 }
#declare Ring = difference { cylinder { <0, -0.05, 0>, <0, 0.05, 0>, 0.9 } cylinder { <0, -0.1, 0>, <0, 0.1, 0>, 0.4 } }
light_source { <-1.7, 4.1, 0.3> rgb <1, 0.8, 0.5> projected_through { object { Ring translate y * 2.05 } } translate x * 0.4 }
light_source { <2.3, 3.7, 0.9> rgb <0.5, 0.6, 1> shadowless projected_through { sphere { <2.2, 2.1, 0.8>, 0.6 } } }
light_source { <0.4, 5.1, 2.6> rgb <0.6, 1, 0.5> area_light 0.8 * x, 0.8 * z, 3, 3 adaptive 1
  projected_through { box { <-0.4, 2.4, 1.4>, <1.1, 2.5, 2.7> } } }
// above the ring: no shadow; below: a shadow
sphere { <-1.3, 3.0, 0.3>, 0.2 pigment { rgb 1 } }
sphere { <-1.1, 0.5, 0.45>, 0.5 pigment { rgb <0.9, 0.3, 0.3> } }
plane { y, 0 pigment { rgb 0.9 } }

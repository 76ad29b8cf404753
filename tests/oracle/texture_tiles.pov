// Tests: the old `tiles` texture: two textures (the first layered, with its own normal and finish; tile2 with reflection) in a checker, transformed after the block; a tiles on a sphere, scaled.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.2, -4.6> look_at <0, 0.1, 0> angle 55 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
#declare T2 = texture { pigment { rgb <0.2, 0.25, 0.3> } finish { reflection 0.3 specular 0.5 } }
plane { y, -1.01
  texture {
    tiles {
      texture { pigment { marble turbulence 0.8 color_map { [0 rgb 0.95] [0.6 rgb <0.6, 0.5, 0.4>] [1 rgb 0.3] } scale 0.4 } normal { bumps 0.3 scale 0.05 } }
      texture { pigment { gradient x color_map { [0 rgbt <1, 0, 0, 1>] [0.5 rgbt <1, 0.2, 0.1, 0.4>] [1 rgbt <1, 0, 0, 1>] } scale 0.3 } }
      tile2
      texture { T2 }
    }
    scale 0.8 rotate 20*y translate <0.013, 0, 0.013>
  } }
sphere { <-0.7, 0.02, 0.3>, 0.95 pigment { rgb 0.8 } finish { reflection 0.2 phong 0.6 } }
sphere { <1.1, -0.3, -0.8>, 0.7
  texture { tiles { texture { pigment { rgb <0.2, 0.6, 0.3> } finish { phong 0.8 } } tile2 texture { pigment { rgb <0.9, 0.8, 0.2> } } } scale 0.35 translate 0.013 } }

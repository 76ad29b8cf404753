// Tests: layered textures: a partly transparent checker layer over a base colour (last texture is on top), with per-layer finishes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.6, -6.6> look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
sphere { <-1.2, 1, 0>, 1
  texture { pigment { rgb <0.9, 0.7, 0.1> } finish { phong 0.6 } }
  texture { pigment { checker rgbt <0.1, 0.2, 0.8, 0> rgbt <1, 1, 1, 1> scale 0.37 } }
}
sphere { <1.2, 1, 0>, 1
  texture { pigment { rgb <0.8, 0.1, 0.1> } }
  texture { pigment { gradient y colour_map { [0 rgbf <0.1, 0.9, 0.2, 0.9>] [1 rgbt <1, 1, 1, 0.2>] } scale 0.61 } finish { specular 0.6 } }
  texture { pigment { checker rgbf <1, 1, 0.3, 0.7> rgbt 1 scale 0.29 translate 0.05 } finish { reflection 0.2 } }
}
plane { y, 0 texture { pigment { rgb 0.8 } } texture { pigment { checker rgbt <0.1, 0.1, 0.1, 0.5> rgbt 1 scale 0.9 translate <0.2, 0, 0.1> } } }

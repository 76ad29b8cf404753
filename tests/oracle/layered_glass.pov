// Tests: layered textures on refracting glass: a patterned filter layer over clear glass, reflection on the top layer only.
#version 3.7;
global_settings { assumed_gamma 1.0 }
global_settings { max_trace_level 10 }
camera { location <0.3, 2.2, -5.3> look_at <0, 0.9, 0> }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-1.1, 1, 0>, 1
  texture { pigment { rgbf <0.9, 1, 0.9, 0.95> } finish { ambient 0 diffuse 0 } }
  texture { pigment { checker rgbf <1, 0.3, 0.2, 0.6> rgbt 1 scale 0.3 } finish { reflection 0.15 phong 0.5 } }
  interior { ior 1.4 }
}
sphere { <1.2, 0.8, 0>, 0.8
  texture { pigment { rgbt <1, 1, 0.8, 0.9> } }
  texture { pigment { gradient y colour_map { [0 rgbf <0.2, 0.4, 1, 0.9>] [1 rgbt <1, 1, 1, 1>] } scale 0.7 translate -0.05*y } }
  interior { ior 1.2 fade_distance 0.8 fade_power 2 }
}
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 scale 0.53 translate <0.21, 0, 0.37> } }

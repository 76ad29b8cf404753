// Tests: photons with the default jitter (POV-Ray's random table), a spotlight with fade_distance and fade_power, a pass_through object before the target, a given gather radius and a texture_map on the target.
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.015 radius 0.09 } }
camera { location <0.3, 3.1, -4.7> look_at <0, 0.2, 0> angle 50 }
light_source { <1.1, 6.3, -2.7> rgb 1.6 spotlight point_at <0.1, 0, 0.2> radius 22 falloff 31 tightness 3
  fade_distance 5 fade_power 1 photons { refraction on reflection on } }
plane { y, 0 pigment { rgb <0.9, 0.85, 0.8> } finish { diffuse 0.7 ambient 0.05 } }
sphere { <0.05, 0.7, 0.03>, 0.7
  texture { gradient x texture_map {
    [0.3 pigment { rgbf <1, 0.8, 0.8, 0.92> } finish { ambient 0 diffuse 0 specular 0.3 }]
    [0.7 pigment { rgbf <0.8, 0.9, 1, 0.95> } finish { ambient 0 diffuse 0 reflection 0.1 }] } scale 0.71 }
  interior { ior 1.4 }
  photons { target refraction on reflection on collect off }
}
box { <-0.6, 2.1, -0.7>, <0.9, 2.13, 0.8> pigment { rgbf <0.7, 1, 0.7, 0.9> }
  photons { pass_through } }

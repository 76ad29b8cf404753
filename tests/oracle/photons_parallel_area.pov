// Tests: photons from a parallel light and from an area light with photons { area_light }, a reflective target (reflection only from the light's side), collect off on the floor's back wall, and a max_trace_level and adc_bailout of the photon block.
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.025 jitter 0.2 max_trace_level 4 adc_bailout 0.01 } }
camera { location <0.3, 3.1, -4.7> look_at <0, 0.4, 0> angle 55 }
light_source { <-3.1, 5.3, -2.7> rgb 0.7 parallel point_at <0, 0, 0.1> photons { reflection on refraction on } }
light_source { <2.9, 4.1, -1.3> rgb 0.8 area_light <0.4, 0, 0>, <0, 0, 0.4>, 3, 3
  photons { refraction on reflection on area_light } }
plane { y, 0 pigment { rgb <0.9, 0.85, 0.8> } finish { diffuse 0.7 ambient 0.05 } }
plane { z, 2.03 pigment { rgb <0.7, 0.8, 0.9> } finish { diffuse 0.6 ambient 0.05 } photons { collect off } }
sphere { <0.55, 0.55, 0.23>, 0.55 pigment { rgb <0.8, 0.8, 0.85> } finish { ambient 0 diffuse 0.1 reflection 0.85 }
  photons { target reflection on } }
sphere { <-0.85, 0.5, -0.27>, 0.5 pigment { rgbf <1, 1, 1, 0.97> } finish { ambient 0 diffuse 0 }
  interior { ior 1.6 } photons { target } }

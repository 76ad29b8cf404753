// Tests: dispersion: a glass prism with `dispersion` and `dispersion_samples` splits refracted rays into bands of the spectrum (POV-Ray's hue table and band iors), seen against a stripe pattern; a second glass without `ior` ignores its dispersion (POV-Ray gives it the atmosphere's).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0.13, 1.6, -5.1> look_at <0.07, 0.9, 0.1> angle 45 }
light_source { <-3.1, 6.3, -4.7> rgb 1 }
plane { z, 2.03 pigment { gradient x color_map { [0.5 rgb 0.05] [0.5 rgb 1] } scale 0.37 translate 0.011 } finish { diffuse 0.9 ambient 0.1 } }
plane { y, -0.01 pigment { rgb 0.4 } }
prism { linear_sweep linear_spline 0, 1.6, 4, <-0.7, -0.43>, <0.7, -0.43>, <0, 0.78>, <-0.7, -0.43>
  rotate y*7 translate <-0.61, 0.03, 0.31>
  pigment { rgbf <1, 1, 1, 0.97> } finish { ambient 0 diffuse 0 specular 0.3 }
  interior { ior 1.5 dispersion 1.12 dispersion_samples 9 } }
sphere { <1.31, 0.71, 0.2>, 0.55 pigment { rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 }
  interior { dispersion 1.3 } }

// Tests: dispersion with photons: photons refracted by a dispersing glass prism split into one photon per band (dispersion_samples 5), each with its band's hue and ior, so the caustic on the floor is a spectrum; camera rays through the prism disperse too.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 photons { spacing 0.012 jitter 0 } }
camera { location <0.21, 4.3, -3.9> look_at <0.33, 0.1, 0.4> angle 52 }
light_source { <-4.3, 3.1, -0.63> rgb 1.2 photons { refraction on reflection off } }
light_source { <1.1, 6.3, -4.7> rgb 0.25 shadowless }
plane { y, 0 pigment { rgb 0.85 } finish { diffuse 0.8 ambient 0.02 } }
prism { linear_sweep linear_spline 0, 1.3, 4, <-0.5, -0.31>, <0.5, -0.31>, <0, 0.56>, <-0.5, -0.31>
  rotate x*90 rotate y*23 translate <-0.87, 0.82, 0.51>
  pigment { rgbf <1, 1, 1, 0.97> } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 dispersion 1.25 dispersion_samples 5 }
  photons { target refraction on reflection off collect off } }

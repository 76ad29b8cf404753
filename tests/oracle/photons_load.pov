// Tests: photons `load_file`: the surface and media maps of photons_media.pov (count 5000) as POV-Ray 3.7.0.10 saved them (photons_load.ph, its binary layout), loaded by both renderers instead of shooting; the gather radii are chosen anew from the loaded kd-tree order. The name is relative to the working folder, as POV-Ray opens it: make check copies the file to tests/photon-files/ in the build folder (run snell-compare by hand from there).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6
  photons { count 5000 media 60, 1.5 jitter 0.4 load_file "tests/photon-files/photons_load.ph" } }
camera { location <0.31, 5.3, -6.2> look_at <0.1, 0.4, 0.2> angle 48 }
light_source { <0.2, 7.1, -5.3> rgb 0.35 photons { refraction off reflection off } media_interaction off }
light_source { <-30.3, 0.83, 0.07> rgb <1.4, 1.2, 1.0>
  spotlight radius 1.3 falloff 1.6 point_at <0, 0.81, 0.02>
  photons { refraction on reflection on } }
box { <-6, -1, -6>, <6, 0, 6> pigment { checker rgb 0.8, rgb <0.2, 0.15, 0.3> scale 0.71 translate <0.13, 0, 0.27> }
  finish { diffuse 0.7 } }
box { <-2.43, -0.07, -2.21>, <2.57, 1.63, 2.39> hollow
  pigment { rgbf 1 }
  interior { media { scattering { 1, rgb 0.45 extinction 0.6 } method 3 intervals 1 samples 3 } }
  photons { target } }
sphere { <0, 0, 0>, 1 scale <0.35, 0.6, 0.6> translate <-1.41, 0.82, 0.03>
  pigment { rgbf <0.97, 1, 0.96, 0.97> } finish { ambient 0 diffuse 0 reflection 0.02 }
  interior { ior 1.45 } photons { target reflection off refraction on collect off } }
box { <-0.05, 0.03, -0.63>, <0.05, 1.51, 0.67> rotate y*31 translate <1.23, 0, 0.18>
  pigment { rgb <0.2, 0.9, 1> } finish { ambient 0 diffuse 0.1 reflection <0.3, 0.85, 1> }
  photons { target reflection on collect off } }

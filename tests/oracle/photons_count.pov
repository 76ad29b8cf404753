// Tests: photons: `count` instead of spacing (POV-Ray's estimate of the spacing from the targets' bounding spheres), a reflective metal ring as a second target, gather counts and expand_thresholds.
#version 3.7;
global_settings { assumed_gamma 1.0
  photons { count 4000 jitter 0 gather 15, 60 expand_thresholds 0.3, 30 autostop 0 } }
camera { location <0.3, 3.1, -4.7> look_at <0, 0.2, 0> angle 50 }
light_source { <2.1, 5.3, -1.7> rgb 1 photons { refraction on reflection on } }
plane { y, 0 pigment { rgb <0.9, 0.85, 0.8> } finish { diffuse 0.7 ambient 0.05 } }
sphere { <-0.75, 0.6, 0.53>, 0.6
  pigment { rgbf <0.9, 0.95, 1, 0.9> }
  finish { ambient 0 diffuse 0 specular 0.4 roughness 0.01 }
  interior { ior 1.45 }
  photons { target refraction on reflection off collect off }
}
difference {
  cylinder { <0, 0, 0>, <0, 0.5, 0>, 1.0 }
  cylinder { <0, -0.1, 0>, <0, 0.6, 0>, 0.93 }
  translate <0.83, 0, 0.27>
  pigment { rgb <1, 0.8, 0.4> }
  finish { ambient 0 diffuse 0.1 reflection { 0.8 metallic } }
  photons { target 0.7 reflection on refraction off }
}

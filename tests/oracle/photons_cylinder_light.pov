// Tests: photons from a cylinder light: the photons start across the light's tube (POV-Ray shoots a cylinder light as a parallel one) and carry its attenuation by their distance from the axis (full within radius, smooth to nothing at falloff, tightness), so the glass sphere's caustic is cut to the tube; a second, wider cylinder light with tightness 2 lights the ring's reflection caustic.
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.0103 jitter 0 } }
camera { location <0.3, 3.1, -4.7> look_at <0, 0.2, 0> angle 50 }
light_source { <-3.07, 4.1, 2.37> rgb 1.6 cylinder point_at <0.03, 0.8, 0.05> radius 0.41 falloff 0.67
  photons { refraction on reflection on } }
light_source { <2.9, 5.3, 1.9> rgb 0.9 cylinder point_at <1.05, 0, 0.62> radius 0.7 falloff 1.13 tightness 2
  photons { reflection on } }
light_source { <-4.1, 3.3, -5.2> rgb 0.25 shadowless }
plane { y, 0 pigment { rgb <0.9, 0.85, 0.8> } finish { diffuse 0.7 ambient 0.05 } }
sphere { <0.05, 0.8, 0.03>, 0.8
  pigment { rgbf <0.95, 0.97, 1, 0.95> }
  finish { ambient 0 diffuse 0 specular 0.4 roughness 0.01 reflection 0.05 }
  interior { ior 1.5 }
  photons { target refraction on reflection on collect off }
}
difference {
  cylinder { <0, 0, 0>, <0, 0.45, 0>, 0.6 }
  cylinder { <0, -0.1, 0>, <0, 0.6, 0>, 0.55 }
  translate <1.23, 0, 0.87>
  pigment { rgb <1, 0.8, 0.4> }
  finish { ambient 0 diffuse 0.1 reflection { 0.8 metallic } }
  photons { target reflection on refraction off }
}

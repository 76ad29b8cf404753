// Caustics: a glass sphere and a metal ring focus a light's photons on a
// checkered floor (refraction and reflection photons, the default gather
// and radius estimate, jitter 0), bench/scenes/caustics.pov with the photon
// spacing as its knob: SP, 0.02 when not declared.
#version 3.7;
#ifndef (SP) #declare SP = 0.02; #end
global_settings { assumed_gamma 1.0 max_trace_level 10 photons { spacing SP jitter 0 } }
camera { location <0.3, 3.1, -4.7> look_at <0, 0.3, 0> angle 50 right x*image_width/image_height }
light_source { <2.1, 5.3, -1.7> rgb 1.2 photons { refraction on reflection on } }
light_source { <-4, 3, -5> rgb 0.25 shadowless }
plane { y, 0 pigment { checker rgb <0.9, 0.85, 0.8> rgb <0.75, 0.72, 0.7> scale 0.51 }
  finish { diffuse 0.7 ambient 0.05 } }
sphere { <-0.45, 0.7, 0.23>, 0.7
  pigment { rgbf <0.95, 0.97, 1, 0.95> }
  finish { ambient 0 diffuse 0 specular 0.4 roughness 0.01 reflection { 0.02, 0.3 fresnel } }
  interior { ior 1.5 }
  photons { target refraction on reflection on collect off }
}
difference {
  cylinder { <0, 0, 0>, <0, 0.45, 0>, 0.9 }
  cylinder { <0, -0.1, 0>, <0, 0.6, 0>, 0.85 }
  translate <1.13, 0, 0.77>
  pigment { rgb <1, 0.8, 0.4> }
  finish { ambient 0 diffuse 0.1 reflection { 0.8 metallic } }
  photons { target reflection on refraction off }
}

// Tests: finish irid: thin-film tint of each light's diffuse, phong and specular (amount, thickness, turbulence) and of reflections, with irid_wavelength in global_settings.
#version 3.7;
global_settings { assumed_gamma 1.0 irid_wavelength <0.61, 0.47, 0.39> }
camera { location <0, 2.3, -6> look_at <0, 0.7, 0> }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 4, -3> rgb <0.5, 0.6, 0.7> }
plane { y, 0 pigment { checker rgb <0.8, 0.7, 0.5> rgb <0.3, 0.4, 0.6> translate 0.013 } }
sphere { <-2.1, 0.9, 0>, 0.9 pigment { rgb <0.7, 0.7, 0.7> }
  finish { phong 0.6 irid { 0.5 thickness 0.4 } } }
sphere { <0, 0.9, 0.3>, 0.9 pigment { rgb <0.5, 0.6, 0.9> }
  finish { specular 0.5 reflection 0.4 irid { 0.35 thickness 1.7 turbulence 0.6 } } }
sphere { <2.1, 0.9, 0>, 0.9 pigment { rgb <0.9, 0.5, 0.3> }
  finish { diffuse 0.8 irid { 0.7 turbulence <0.3, 5, 5> thickness 0.9 } } }

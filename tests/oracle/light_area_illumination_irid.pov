// Tests: [area] area_illumination with irid: every sample's diffuse, phong and specular are tinted by the thin film, its angle taken from the light's centre direction (POV-Ray's ComputeFullAreaDiffuseLight), a turbulent film thickness and an oriented circular light.
#version 3.7;
global_settings { assumed_gamma 1.0 irid_wavelength <0.63, 0.49, 0.37> }
camera { location <0, 2.4, -6> look_at <0, 0.7, 0> }
light_source { <-3.1, 2.3, -2.2> rgb <1, 0.95, 0.85> * 1.3 area_light 4.3 * x, 2.1 * z, 7, 4
  fade_distance 2.3 fade_power 1 area_illumination }
light_source { <2.6, 3.9, -1.3> rgb <0.5, 0.6, 0.9> area_light 1.7 * x, 1.7 * z, 4, 4 circular orient area_illumination }
plane { y, 0 pigment { checker rgb <0.8, 0.7, 0.5> rgb <0.3, 0.4, 0.6> translate 0.013 } finish { irid { 0.3 thickness 0.6 } } }
sphere { <-1.9, 0.85, 0>, 0.85 pigment { rgb <0.7, 0.7, 0.7> }
  finish { phong 0.6 irid { 0.5 thickness 0.4 } } }
sphere { <0, 0.85, 0.4>, 0.85 pigment { rgb <0.5, 0.6, 0.9> }
  finish { specular 0.5 irid { 0.45 thickness 1.7 turbulence 0.6 } } }
sphere { <1.9, 0.85, 0>, 0.85 pigment { rgb <0.9, 0.5, 0.3> }
  finish { diffuse 0.8, 0.3 irid { 0.7 thickness 0.9 } } }

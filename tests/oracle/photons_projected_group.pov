// Tests: photons from a projected_through light start past its object (a light that misses it shoots nothing there), and a light in a light_group shoots no photons (POV-Ray 3.7 leaves light-group lights out of its photon pass).
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.015 jitter 0 } }
camera { location <0.3, 3.4, -4.2> look_at <0.1, 0.2, 0.1> angle 55 }
light_source { <0.9, 5.3, -1.1> rgb 1 photons { refraction on }
  projected_through { box { <0.41, 1.6, -1.05>, <1.45, 1.9, 1.2> } } }
light_source { <1.6, 4.1, -3.9> rgb 0.15 }
plane { y, 0 pigment { rgb <0.9, 0.85, 0.8> } finish { diffuse 0.7 ambient 0.05 } }
sphere { <0.45, 0.6, 0.03>, 0.45
  pigment { rgbf <0.95, 0.97, 1, 0.95> } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } photons { target refraction on collect off } }
light_group {
  light_source { <-3.1, 4.3, -1.2> rgb 0.8 photons { refraction on } }
  sphere { <-1.35, 0.5, 0.4>, 0.4
    pigment { rgbf <1, 0.9, 0.8, 0.95> } finish { ambient 0 diffuse 0 }
    interior { ior 1.4 } photons { target refraction on collect off } }
  plane { y, 0.001 clipped_by { box { <-2.6, -1, -0.8>, <-0.2, 1, 1.6> } } pigment { rgb 0.7 } }
  global_lights on
}

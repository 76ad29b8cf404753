// Tests: photons in media: a media slab thinner than one photon step takes no sample, which in POV-Ray turns the photons crossing it NaN (stored black); the slab is a refracting target, so the floor under it has only those photons' light.
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.02 jitter 0 media 10 } }
camera { location <0.3, 3.1, -4.7> look_at <0, 0.2, 0> angle 50 }
light_source { <2.1, 5.3, -1.7> rgb 1 photons { refraction on reflection on } }
plane { y, 0 pigment { rgb <0.9, 0.85, 0.8> } finish { diffuse 0.7 ambient 0.05 } }
sphere { <0.05, 0.8, 0.03>, 0.5
  pigment { rgbf <0.95, 0.97, 1, 0.95> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.5 }
  photons { target refraction on reflection on collect off }
}
box { <-3, 0.11, -3>, <3, 0.114, 3> hollow pigment { rgbf 1 } 
  interior { media { scattering { 1, rgb 0.1 } intervals 1 } } photons { target refraction on collect off } }

// Tests: photons `save_file`: the caustic of photons_caustic.pov with its map written to a file after it is built (relative to the working folder; make check makes tests/photon-files/ in the build folder); saving changes nothing in the picture.
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.02 jitter 0 save_file "tests/photon-files/photons_save.ph" } }
camera { location <0.3, 3.1, -4.7> look_at <0, 0.2, 0> angle 50 }
light_source { <2.1, 5.3, -1.7> rgb 1 photons { refraction on reflection on } }
light_source { <-4.1, 3.3, -5.2> rgb 0.2 shadowless photons { refraction on } }
plane { y, 0 pigment { rgb <0.9, 0.85, 0.8> } finish { diffuse 0.7 ambient 0.05 } }
sphere { <0.05, 0.8, 0.03>, 0.8
  pigment { rgbf <0.95, 0.97, 1, 0.95> }
  finish { ambient 0 diffuse 0 specular 0.4 roughness 0.01 reflection 0.05 }
  interior { ior 1.5 }
  photons { target refraction on reflection on collect off }
}

// A beam of light through scattering media, and a glowing cloud of varying
// density. Knobs: MM (media method), MI (intervals), MS (samples), all at
// POV-Ray 3.7's defaults when not declared (method 3, 1 interval, 10 samples).
#version 3.7;
#ifndef (MM) #declare MM = 3; #end
#ifndef (MI) #declare MI = 1; #end
#ifndef (MS) #declare MS = 10; #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1.5, 0> angle 50 right x*image_width/image_height }
light_source { <-3, 7, 2>, rgb 2 spotlight point_at <0.5, 0, 0> radius 8 falloff 14 }
light_source { <5, 6, -6>, rgb 0.4 }
plane { y, 0 pigment { rgb 0.6 } }
box { <-6, -0.1, -10>, <6, 8, 6> pigment { rgbt 1 } hollow
  interior { media { method MM intervals MI samples MS scattering { 1, 0.05 } } } }
sphere { <1.2, 1.4, -1>, 1 pigment { rgbt 1 } hollow
  interior { media { method MM intervals MI samples MS emission <0.9, 0.4, 0.1> absorption 0.6
    density { spherical color_map { [0 rgb 0] [0.4 rgb 0.3] [1 rgb 1] } warp { turbulence 0.5 } } } }
  translate 0 }
sphere { <-1.5, 0.7, 0>, 0.7 pigment { rgb <0.2, 0.5, 0.9> } }

// Tests: media densities: a pattern with a color_map, two densities multiplied, a transform in the media moving the densities before it, the object's transform moving its media, a declared density and a declared media, turbulence on a density.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> right x*4/3 }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
#declare Ball = density { spherical color_map { [0 rgb 0] [0.5 rgb <0.2, 0.5, 1>] [1 rgb 1] } }
#declare Fire = media { emission <1, 0.4, 0.1> density { Ball } }
sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { Fire } } translate <-1.4, 1, 0> }
sphere { 0, 1 pigment { rgbt 1 } hollow
  interior { media { absorption 2 emission 0.3
    density { gradient y color_map { [0 rgb 1] [1 rgb 0] } translate -0.5*y }
    scale 1.5
    density { Ball warp { turbulence 0.4 } } } }
  scale <1, 1.3, 1> translate <1.4, 1.3, 0.3> }

// Tests: an area light lighting scattering media: each media sample takes the area light's adaptive shadow, as POV-Ray's TestShadow does, and a spotlight.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> right x*4/3 }
light_source { <4, 8, -5> rgb 1 area_light <1.5, 0, 0>, <0, 0, 1.5>, 4, 4 adaptive 1 }
light_source { <-2, 5, 1> rgb <1, 0.8, 0.6> spotlight point_at <0, 0, 0> radius 10 falloff 20 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <0, 1, 0>, 1.2 pigment { rgbt 1 } hollow
  interior { media { samples 3 scattering { 2, <0.4, 0.5, 0.6> } absorption 0.1
    density { spherical color_map { [0 rgb 0] [1 rgb 1] } scale 1.2 translate <0, 1, 0> } } } }

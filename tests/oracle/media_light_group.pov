// Tests: light groups in media: the media along a ray is lit by the lights of the object the ray ends on, so a red spot in a light group lights no media and the blue global spot lights none in front of the group's sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <10, 6, -20> direction <0, 0, 1.5> look_at <0, 4, 0> }
media { scattering { 1, rgb 0.03 } absorption 0.005 samples 5 }
light_source { <0, 15, 0> color rgb 0.5 media_interaction off shadowless }
light_group {
  light_source { <-10, 15, -5> color rgb <1, 0.3, 0.3> * 2 spotlight point_at <0, 5, 0> radius 10 falloff 15 tightness 1 }
  sphere { <0, 5, 0>, 1 pigment { rgb 1 } finish { ambient 0.3 diffuse 0.7 phong 1 } }
}
light_source { <10, 15, -5> color rgb <0.3, 0.3, 1> * 2 spotlight point_at <0, 5, 0> radius 10 falloff 15 tightness 1 }
box { <-20, 0, -20>, <20, 20, 20> pigment { rgb 1 } finish { ambient 0.2 diffuse 0.5 } hollow }

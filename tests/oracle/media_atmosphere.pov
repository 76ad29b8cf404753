// Tests: atmospheric media seen from inside a hollow room: spotlight beams (media_attenuation on dims their shadow rays through the media), a light with media_interaction off lighting surfaces only, a shadowless light, and an object's shadow in the beams.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <10, 6, -20> direction <0, 0, 1.5> look_at <0, 4, 0> }
media { scattering { 1, rgb 0.03 } absorption 0.005 samples 5 }
light_source { <0, 15, 0> color rgb 0.7 media_interaction off shadowless }
light_source { <-10, 15, -5> color rgb <1, 0.3, 0.3> * 2 spotlight point_at <0, 5, 0> radius 10 falloff 15 tightness 1 media_attenuation on }
light_source { <10, 15, -5> color rgb <0.3, 0.3, 1> * 2 spotlight point_at <0, 5, 0> radius 10 falloff 15 tightness 1 }
box { <-20, 0, -20>, <20, 20, 20> pigment { rgb 1 } finish { ambient 0.2 diffuse 0.5 } hollow }
sphere { <0, 5, 0>, 1 pigment { rgb 1 } finish { ambient 0.3 diffuse 0.7 phong 1 } }

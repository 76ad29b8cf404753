// Tests: cylinder lights in atmospheric media: the lit stretch of a ray is the part inside the light's tube (of radius falloff) beyond the light's plane, with an object's shadow in one beam and media_attenuation on the other.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <10, 6, -20> direction <0, 0, 1.5> look_at <0, 4, 0> }
media { scattering { 1, rgb 0.03 } absorption 0.005 samples 5 }
light_source { <0, 15, 0> color rgb 0.5 media_interaction off shadowless }
light_source { <-3.1, 16, -1.2> color rgb <1, 0.3, 0.3> * 2 cylinder point_at <0.4, 0, 0.7> radius 1.3 falloff 2.1 tightness 1 }
light_source { <6.2, 15, 2.3> color rgb <0.3, 0.4, 1> * 2 cylinder point_at <4.1, 0, -1.9> radius 0.9 falloff 1.6 media_attenuation on }
box { <-20, 0, -20>, <20, 20, 20> pigment { rgb 1 } finish { ambient 0.2 diffuse 0.5 } hollow }
sphere { <-0.6, 5.3, 0.1>, 1 pigment { rgb 1 } finish { ambient 0.3 diffuse 0.7 phong 1 } }

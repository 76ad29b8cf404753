// Tests: #declare of floats, vectors, colours, pigments, finishes, textures and objects, used by name (object { Id mods }).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare R = 0.7;
#declare Gap = 2*R + 0.25;
#declare Centre = <0, R, 0.3>;
#declare C_Warm = rgb <0.9, 0.5, 0.2>;
#declare C_Cool = color rgb <0.2, 0.5, 0.9>;
#declare P_Check = pigment { checker C_Warm C_Cool scale 0.3 }
#declare F_Shine = finish { phong 0.6 phong_size 25 }
#declare T_Plain = texture { pigment { C_Cool } finish { F_Shine } }
#declare Ball = sphere { 0, R }
#declare Pair = union { object { Ball translate -x*Gap/2 } object { Ball translate x*Gap/2 } }
camera { location Centre + <0.3, 2.3, -6.1> look_at Centre }
#declare C_Light = (C_Warm + C_Cool)*0.8;
light_source { Centre + <-3.5, 5.5, -4.5>, C_Light }
object { Ball translate Centre - x*Gap pigment { P_Check } finish { F_Shine } }
object { Ball translate Centre texture { T_Plain } }
object { Ball translate Centre + x*Gap pigment { C_Warm } }
object { Pair scale 0.5 translate Centre + <0, 1.2, 1> pigment { P_Check rotate y*45 } }
plane { y, 0 pigment { P_Check scale 3 translate <0.13, 0, 0.11> } }

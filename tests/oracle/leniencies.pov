// Tests: [lang] [CSG] POV-Ray's leniencies in one picture: vector components without commas and with a trailing one, a declared object and light written alone, an array declared without ';', a bare `union { S mods }`, an empty union, stray '#', `default` without '#', max_trace_level outside global_settings.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.3, -6> look_at <0, 0.6, 0> }
#declare L = light_source { <3.1 5.2 -4.3> rgb 1 }
L
#declare S = sphere { <-1.2, 0.5, 0.1> 0.6 pigment { rgb <0.8 0.3 0.2> } }
S
#declare A = array[2]
#declare A[0] = box { <0.4 0 -0.4> <1.2 0.8 0.4> pigment { rgb <0.2,0.6,0.9,> } }
A[0]
union { }
# sphere { <0.1, 1.6, 1.1> 0.3 pigment { rgb 1 } } #
default { finish { ambient 0.2 } }
union { S translate <0.7, 1.2, 1.3> }
plane { y, 0 pigment { checker rgb 0.2 rgb 0.9 scale 1.01 translate 0.013 } }
max_trace_level 3

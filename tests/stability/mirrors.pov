// Camera inside a mirror sphere, no lights: every level adds ambient 0.1
// times reflection 0.5^k, so the picture is 0.1*(1 - 0.5^m)/(1 - 0.5) for
// max_trace_level m (Declare=MTL=m). Checked by check.py mirrors.
#version 3.7;
#ifndef (MTL) #declare MTL = 5; #end
global_settings { assumed_gamma 1.0 max_trace_level MTL }
camera { location <0, 0, 0> look_at <0, 0, 1> }
sphere { <0, 0, 0>, 10 pigment { rgb 1 } finish { ambient 0.1 diffuse 0 reflection 0.5 } }

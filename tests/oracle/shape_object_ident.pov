// Tests: a shape keyword with a declared object first (mesh { S translate x }, box { S ... }) is that object with modifiers, as POV-Ray's Parse_Object_Id reads it.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare S = sphere { 0, 1 pigment { rgb <1,0.5,0.2> } }
mesh { S translate x }
box { S translate -x scale 0.8 pigment { rgb <0.2,0.5,1> } }
light_source { <0,5,-5> rgb 1 }
camera { location <0,0,-5> look_at 0 }

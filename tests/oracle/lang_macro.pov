// Tests: #macro producing objects, a macro returning a value, a by-reference parameter modified inside, and #local scoping.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -6.6> look_at <0, 0.7, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#macro Mix(A, B, F) ((1 - F)*A + F*B) #end
#macro Snowman(Pos, Size, Col)
  #local Top = Pos + y*Size*1.6;
  union {
    sphere { Pos + y*Size, Size }
    sphere { Top + y*Size*0.1, Size*0.6 }
    pigment { Col }
  }
#end
#macro Bump(V) #declare V = V + 1; #end
#declare Count = 0;
Snowman(<-2, 0, 0>, 0.6, rgb Mix(<0.9, 0.2, 0.1>, <0.1, 0.2, 0.9>, 0.0)) Bump(Count)
Snowman(< 0, 0, 0>, 0.5, rgb Mix(<0.9, 0.2, 0.1>, <0.1, 0.2, 0.9>, 0.5)) Bump(Count)
Snowman(< 2, 0, 0>, 0.4, rgb Mix(<0.9, 0.2, 0.1>, <0.1, 0.2, 0.9>, 1.0)) Bump(Count)
// Count is 3 here; Top was local to the macro and must be undefined.
#ifndef (Top)
sphere { <-2.5 + Count, 0.25, -1.2>, 0.25 pigment { rgb <0.9, 0.9, 0.2> } }
#end
plane { y, 0 pigment { rgb 0.7 } }

// Tests: #while loop placing a ring of spheres, positions and colours computed from the loop counter with sin/cos.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.6, -6.3> look_at <0, 0.4, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#declare N = 11;
#declare I = 0;
#while (I < N)
  #declare A = 2*pi*I/N;
  sphere { <2.3*cos(A), 0.4, 2.3*sin(A)>, 0.35
    pigment { rgb <0.5 + 0.45*cos(A), 0.5 + 0.45*sin(A), 0.3 + 0.6*I/N> } }
  #declare I = I + 1;
#end
sphere { <0, 0.7, 0>, 0.7 pigment { rgb 0.8 } finish { reflection 0.5 } }
plane { y, 0 pigment { rgb 0.6 } }

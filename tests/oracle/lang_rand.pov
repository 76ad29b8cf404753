// Tests: seed() and rand() streams: a field of spheres whose positions, sizes and colours come from two independent random streams.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6.3, -7.4> look_at <0, 0, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#declare S1 = seed(1234);
#declare S2 = seed(99);
#for (I, 1, 40)
  #declare P = <rand(S1)*8 - 4, 0, rand(S1)*6 - 2>;
  #declare R = 0.1 + 0.25*rand(S2);
  sphere { P + y*R, R pigment { rgb <rand(S2), rand(S2), rand(S1)> } }
#end
plane { y, 0 pigment { rgb 0.7 } }

// Tests: a blob of 400 sphere components (seeded rand placement), some negative: the component tree finds the right few per ray; `hierarchy on`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -2.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
#declare R = seed(7);
blob { threshold 0.5
#declare I = 0;
#while (I < 400)
  sphere { <rand(R)*6-3, rand(R)*3-1.5, rand(R)*4-2>, 0.45 + 0.2*rand(R), (mod(I, 7) = 3 ? -0.6 : 1) }
#declare I = I + 1;
#end
  hierarchy on
  pigment { rgb <1, 0.45, 0.3> } finish { phong 0.4 } rotate 10*y }

// Tests: arrays of vectors and colours (initialised and assigned), dimension_size, and a 2-D array lookup placing spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.6, -6.6> look_at <0, 0.5, 0.5> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#declare Pos = array[4] { <-2.1, 0.5, 0>, <-0.7, 0.5, 0.6>, <0.7, 0.5, 0>, <2.1, 0.5, 0.6> }
#declare Col = array[4];
#declare Col[0] = rgb <0.9, 0.3, 0.1>;
#declare Col[1] = rgb <0.2, 0.8, 0.3>;
#declare Col[2] = rgb <0.2, 0.4, 0.9>;
#declare Col[3] = rgb <0.9, 0.8, 0.2>;
#declare Size = array[2][2] { { 0.5, 0.35 }, { 0.45, 0.3 } }
#declare I = 0;
#while (I < dimension_size(Pos, 1))
  sphere { Pos[I], Size[mod(I, 2)][div(I, 2)] pigment { Col[I] } }
  #declare I = I + 1;
#end
plane { y, 0 pigment { rgb 0.7 } }

// Tests: #switch with #case, #range, #else, fall-through and #break, plus #if/#elseif/#else, choosing colours for a row of spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -7.1> look_at <0, 0.5, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#for (I, 0, 6)
  #declare C = <0, 0, 0>;
  #switch (I)
    #case (0)
      #declare C = <0.9, 0.1, 0.1>;
      #break
    #case (1)
      #declare C = <0.1, 0.9, 0.1>;
      // falls through into case 2
    #case (2)
      #declare C = C + <0, 0, 0.8>;
      #break
    #range (3, 4.5)
      #declare C = <0.9, 0.8, 0.1>*(I - 2)/2;
      #break
    #else
      #declare C = <0.6, 0.6, 0.6>;
  #end
  #if (I = 6) #declare H = 1.2; #elseif (I > 4) #declare H = 0.8; #else #declare H = 0.4; #end
  sphere { <(I - 3)*1.05, H, 0>, 0.45 pigment { rgb C } }
#end
plane { y, 0 pigment { rgb 0.7 } }

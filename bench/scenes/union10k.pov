// One union of 10,000 parts: a 100x100 grid of small boxes and spheres of
// varying height, nested as a union of 100 row unions, under one texture
// given to the outer union and inherited by every part. A split union
// puts each part in the scene's bounding hierarchy; a union tested as one
// object runs 10,000 tests per ray that reaches it.
//
// Render:  povray +Ibench/scenes/union10k.pov +W640 +H480 +A0.3 -J -D
//     or:  snell  +Ibench/scenes/union10k.pov +W640 +H480 +A0.3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 9, -13>
  right x*image_width/image_height
  look_at <0, 0, 1>
  angle 50
}
background { rgb <0.55, 0.7, 0.9> }
light_source { <-9, 16, -11> rgb 1 }
light_source { <10, 7, -3> rgb 0.35 }

plane { y, 0 pigment { rgb <0.8, 0.78, 0.7> } }

union {
  #declare J = 0;
  #while (J < 100)
    union {
      #declare I = 0;
      #while (I < 100)
        #declare X = (I - 49.5) * 0.2;
        #declare Z = (J - 49.5) * 0.2;
        #declare H = 0.08 + 0.5 * (1 + sin(X * 0.9) * cos(Z * 0.7));
        #if (mod(I + J, 2) = 0)
          box { <X - 0.08, 0, Z - 0.08>, <X + 0.08, H, Z + 0.08> }
        #else
          sphere { <X, H * 0.5, Z>, 0.085 }
        #end
        #declare I = I + 1;
      #end
    }
    #declare J = J + 1;
  #end
  texture {
    pigment { rgb <0.9, 0.45, 0.2> }
    finish { ambient 0.1 diffuse 0.7 phong 0.4 phong_size 30 }
  }
}

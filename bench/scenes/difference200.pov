// A 200-part difference: a slab with 199 spherical pits and round holes
// cut into it, in a 20x10 pattern, lit at a low angle so that every pit
// casts a shadow into itself. Every crossing a ray finds has to be checked
// against the inside of the other 199 parts, so CSG that walks its
// children one after another pays for all of them on every ray.
//
// Render:  povray +Ibench/scenes/difference200.pov +W640 +H480 +A0.3 -J -D
//     or:  snell  +Ibench/scenes/difference200.pov +W640 +H480 +A0.3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 7, -8.5>
  right x*image_width/image_height
  look_at <0, 0, 0.3>
  angle 52
}
background { rgb <0.3, 0.35, 0.45> }
light_source { <-12, 6, -4> rgb 1 }
light_source { <6, 10, -9> rgb 0.3 }

plane { y, -0.6 pigment { checker rgb 0.75 rgb 0.35 scale 0.9 } }

difference {
  box { <-5.05, -0.4, -2.55>, <5.05, 0.25, 2.55> }
  #declare K = 0;
  #while (K < 199)
    #declare I = mod(K, 20);
    #declare J = floor(K / 20);
    #declare X = (I - 9.5) * 0.5;
    #declare Z = (J - 4.5) * 0.5;
    #if (mod(I + J, 3) = 0)
      cylinder { <X, -1, Z>, <X, 1, Z>, 0.11 }
    #else
      sphere { <X, 0.25, Z>, 0.16 + 0.06 * sin(K * 1.7) }
    #end
    #declare K = K + 1;
  #end
  pigment { rgb <0.35, 0.6, 0.85> }
  finish { ambient 0.1 diffuse 0.7 specular 0.3 roughness 0.02 }
}

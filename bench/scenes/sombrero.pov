// A rippled sheet of small spheres, one union per row: 33 unions of 33
// spheres, each sphere with its own colour, a highlight and a little
// reflection. The pattern of POV-Ray's sample advanced/sombrero.pov (a
// union built in a #while loop), which is where a renderer that tests a
// union's children one after another falls off a cliff: POV-Ray splits
// each union into the scene's bounding hierarchy.
//
// Render:  povray +Ibench/scenes/sombrero.pov +W640 +H480 +A0.3 -J -D
//     or:  snell  +Ibench/scenes/sombrero.pov +W640 +H480 +A0.3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 1.6, -2.1>
  right x*image_width/image_height
  look_at <0, -0.15, 0>
  angle 58
}
background { rgb <0.09, 0.085, 0.08> }
light_source { <18, 22, -12> rgb 1 }

#declare N = 16;
#declare Step = 1 / N;
#declare Ball = sphere { 0, Step }
#declare Z = -1;
#while (Z <= 1)
  union {
    #declare X = -1;
    #while (X <= 1)
      #declare H = cos(sqrt(X*X + Z*Z) * 11.5);
      object {
        Ball
        translate <X, H / 4, Z>
        texture {
          pigment { rgb <0.5 + X/2, 0.5 - Z/2, 0.6 + H/3> * (0.3 + 0.7 * abs(H)) }
          finish { ambient 0.15 specular 0.5 roughness 0.04 reflection 0.2 }
        }
      }
      #declare X = X + Step;
    #end
  }
  #declare Z = Z + Step;
#end

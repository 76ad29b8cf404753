// A field of 400 spheres on a 20x20 grid, every third one a mirror, over a
// reflective checkered floor under two lights: enough objects that the
// acceleration structure matters, with shadows and reflections off each.
// Also the scene of the thread-scaling run.
//
// Render:  povray +Ibench/scenes/field.pov +W640 +H480 +A0.3 -J -D
//     or:  snell  +Ibench/scenes/field.pov +W640 +H480 +A0.3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

camera {
  location <0, 6, -14>
  right x*image_width/image_height
  look_at <0, 0, 2>
  angle 55
}
background { rgb <0.5, 0.65, 0.9> }
light_source { <-10, 14, -8> rgb <1, 0.95, 0.85> }
light_source { <12, 8, -4> rgb <0.3, 0.35, 0.45> }

plane {
  y, 0
  pigment { checker rgb <0.85, 0.85, 0.8> rgb <0.15, 0.2, 0.25> }
  finish { ambient 0.05 diffuse 0.7 reflection 0.1 }
}

#declare Mirror = texture {
  pigment { rgb <0.05, 0.05, 0.05> }
  finish { ambient 0 diffuse 0.1 specular 0.8 roughness 0.01 reflection 0.8 }
}
#declare I = 0;
#while (I < 20)
  #declare J = 0;
  #while (J < 20)
    #declare P = <I - 9.5, 0.45, J - 4>;
    #if (mod(I + 2 * J, 3) = 0)
      sphere { P, 0.45 texture { Mirror } }
    #else
      sphere { P, 0.45
        pigment { rgb <0.3 + 0.035 * I, 0.25 + 0.03 * J, 0.9 - 0.04 * I> }
        finish { ambient 0.05 diffuse 0.75 phong 0.6 phong_size 50 }
      }
    #end
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end

// Height fields for scale and translation invariance (check.py hfield): a smooth field and a
// faceted one made by functions (a float and a pigment), a glass field over a mirror one, and a
// field cut by a sphere, seen at an angle, so cell walks, steep walls, smooth normals, inside
// tests and self-hits all count. Every length is multiplied by S and every position shifted by T
// (TX/TY/TZ), as in ref.pov.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

#ifndef (S) #declare S = 1; #end
#ifndef (TX) #declare TX = 0; #end
#ifndef (TY) #declare TY = 0; #end
#ifndef (TZ) #declare TZ = 0; #end
#ifndef (T) #declare T = <TX, TY, TZ>; #end
#macro At(P) (S*(P) + T) #end

camera {
  location At(<1.1, 2.6, -3.4>)
  right x*image_width/image_height
  look_at At(<0.9, 0.2, 0.4>)
  angle 55
}
background { rgb <0.35, 0.5, 0.75> }
light_source { At(<-4.3, 7.1, -5.2>) rgb 1 }
light_source { At(<5.9, 2.7, -3.3>) rgb <0.6, 0.55, 0.4> }

#declare Hills = height_field { function 40, 30 { 0.5 + 0.35 * sin(x * 9.1) * cos(y * 7.3) } smooth }
#declare Steps = height_field { function 24, 24 { pigment { checker rgb 1 rgb 0.2 scale 0.23 } } }
object { Hills pigment { rgb <0.95, 0.6, 0.25> } finish { phong 0.5 }
  translate <-0.5, 0, -0.5> scale <1.4, 0.5, 1.1> rotate y * 20 translate <-0.4, 0.01, 0.5> scale S translate T }
object { Steps pigment { rgb 0.1 } finish { reflection 0.8 }
  translate <-0.5, 0, -0.5> scale <1.1, 0.25, 1.1> rotate y * -15 translate <1.5, 0.01, -0.3> scale S translate T }
object { Hills pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { phong 0.6 } interior { ior 1.45 }
  translate <-0.5, 0, -0.5> scale <0.9, 0.3, 0.9> translate <1.6, 0.32, -0.2> scale S translate T }
intersection {
  object { Steps translate <-0.5, 0, -0.5> scale <1, 0.6, 1> }
  sphere { 0, 0.45 }
  pigment { rgb <0.4, 0.8, 0.5> }
  translate <2.4, 0.2, 1.2> scale S translate T }
plane { y, 0
  pigment { checker rgb 0.9 rgb 0.45 scale 0.5 translate <0.1, 0, 0.1> }
  scale S translate T }

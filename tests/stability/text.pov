// Text for scale and translation invariance (check.py text): thick glyphs with straight and
// curved walls, a hole (the O), seen at an angle over a checkered floor, with shadows, a mirror
// word and a glass word, so walls, caps, inside tests and self-hits all count. Every length is
// multiplied by S and every position shifted by T (TX/TY/TZ), as in ref.pov.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

#ifndef (S) #declare S = 1; #end
#ifndef (TX) #declare TX = 0; #end
#ifndef (TY) #declare TY = 0; #end
#ifndef (TZ) #declare TZ = 0; #end
#ifndef (T) #declare T = <TX, TY, TZ>; #end
#macro At(P) (S*(P) + T) #end

camera {
  location At(<2.9, 2.7, -4.3>)
  right x*image_width/image_height
  look_at At(<1.6, 0.45, 0.2>)
  angle 55
}
background { rgb <0.35, 0.5, 0.75> }
light_source { At(<-4.3, 7.1, -5.2>) rgb 1 }
light_source { At(<5.9, 2.7, -3.3>) rgb <0.6, 0.55, 0.4> }

text { ttf "timrom.ttf" "SOg" 0.9, 0
  pigment { rgb <0.95, 0.6, 0.25> } finish { phong 0.5 }
  rotate y * 20 translate <-0.4, 0.01, 0.3> scale S translate T }
text { ttf "cyrvetic.ttf" "Mir" 0.3, 0
  pigment { rgb 0.1 } finish { reflection 0.8 }
  rotate <-10, -25, 0> translate <1.9, 0.01, -0.6> scale S translate T }
text { ttf "crystal.ttf" "0%" 0.6, 0
  pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { phong 0.6 } interior { ior 1.45 }
  translate <2.4, 0.01, 0.9> scale S translate T }
plane { y, 0
  pigment { checker rgb 0.9 rgb 0.45 scale 0.5 translate <0.1, 0, 0.1> }
  scale S translate T }

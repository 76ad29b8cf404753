// Sphere sweeps for scale and translation invariance (check.py sweep): a linear, a Catmull-Rom
// and a B-spline sweep with radii varying along them, one mirror and one glass, over a checkered
// floor with shadows, so envelopes, end spheres, closing discs, the inside test (glass) and
// self-hits all count. Every length is multiplied by S and every position shifted by T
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
  location At(<0.3, 3.1, -6.3>)
  right x*image_width/image_height
  look_at At(<0.1, 0.6, 0.2>)
  angle 55
}
background { rgb <0.35, 0.5, 0.75> }
light_source { At(<-4.3, 7.1, -5.2>) rgb 1 }
light_source { At(<5.9, 2.7, -3.3>) rgb <0.6, 0.55, 0.4> }

sphere_sweep { linear_spline 5, <-3.1, 0.5, 0.2>, 0.5, <-2.2, 1.6, 0.9>, 0.3, <-1.3, 0.45, -0.4>, 0.45,
  <-0.8, 1.3, -0.2>, 0.15, <-0.2, 0.3, 0.6>, 0.3
  pigment { rgb <0.95, 0.6, 0.25> } finish { phong 0.5 }
  scale S translate T }
sphere_sweep { cubic_spline 6, <-0.5, 0.2, 2.0>, 0.2, <0.2, 0.35, 1.4>, 0.3, <1.0, 1.4, 1.2>, 0.4,
  <1.8, 0.5, 0.9>, 0.25, <2.6, 1.2, 1.5>, 0.35, <3.2, 0.2, 2.0>, 0.2
  pigment { rgb 0.1 } finish { reflection 0.8 }
  scale S translate T }
sphere_sweep { b_spline 6, <0.1, 0.1, -1.9>, 0.3, <0.4, 0.4, -1.2>, 0.5, <1.3, 1.3, -1.5>, 0.45,
  <2.1, 0.3, -1.0>, 0.5, <2.6, 1.0, -0.2>, 0.3, <2.9, 0.2, 0.3>, 0.2
  pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { phong 0.6 } interior { ior 1.45 }
  scale S translate T }
plane { y, 0
  pigment { checker rgb 0.9 rgb 0.45 scale 0.5 translate <0.1, 0, 0.1> }
  scale S translate T }

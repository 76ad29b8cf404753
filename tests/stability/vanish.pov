// A sphere with ior 1, full transmit and no finish terms must vanish: the
// image with it (Declare=WITH=1) equals the image without it. It stands in
// front of the camera, over the floor and across the shadow of the ball.
#version 3.7;
#ifndef (WITH) #declare WITH = 1; #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> }
light_source { <-3, 6, -4>, rgb 1 }
background { rgb <0.2, 0.3, 0.6> }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.2 } }
sphere { <0.8, 0.7, 0.5>, 0.7 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.6 } }
#if (WITH)
  sphere { <0, 1, -1.5>, 1.2
    pigment { rgbt <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } interior { ior 1 } }
#end

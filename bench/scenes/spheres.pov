// The scaling scene: N small spheres at random in the unit cube over a
// checkered floor, one light with shadows. The radius shrinks as N grows
// so that the cube stays about as full and the picture about the same;
// what grows is the number of objects the renderer must sort through.
//
// Render:  povray +Ibench/scenes/spheres.pov Declare=N=100000 +W320 +H240 -D
//     or:  snell  +Ibench/scenes/spheres.pov Declare=N=100000 +W320 +H240
// (bench/run.sh renders it at N = 1e3, 1e4, 1e5 and 1e6.)
#version 3.7;
#ifndef (N) #declare N = 1000; #end
global_settings { assumed_gamma 1.0 }

camera {
  location <1.6, 1.3, -1.4>
  right x*image_width/image_height
  look_at <0.5, 0.45, 0.5>
  angle 50
}
background { rgb <0.6, 0.7, 0.9> }
light_source { <4, 6, -3> rgb 1 }

plane {
  y, -0.02
  pigment { checker rgb <0.9, 0.9, 0.85> rgb <0.2, 0.25, 0.3> scale 0.1 }
  finish { ambient 0.1 diffuse 0.7 }
}

#declare Ball = texture {
  pigment { rgb <0.9, 0.35, 0.1> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 40 }
}
#declare Radius = 0.3 / pow(N, 1/3);
#declare Seq = seed(1234);
#declare I = 0;
#while (I < N)
  sphere { <rand(Seq), rand(Seq), rand(Seq)>, Radius texture { Ball } }
  #declare I = I + 1;
#end

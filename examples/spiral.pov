// A loop-built scene: a spiral staircase of spheres made with #while, coloured by a #macro
// that maps the step number to a hue, around a mirrored column; a scatter of pebbles placed
// with seed()/rand() in a #for loop covers the floor.
//
// Render:  snell  +Iexamples/spiral.pov +Ospiral.png +W640 +H480 +A0.3
//     or:  povray +Iexamples/spiral.pov +Ospiral.png +W640 +H480 +A0.3 -D
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 6.5, -12.5>
  right x*image_width/image_height
  look_at <0, 2.5, 0>
  angle 45
}

background { rgb <0.08, 0.1, 0.16> }
light_source { <-6, 12, -8> rgb <1, 0.95, 0.9> }
light_source { <8, 6, -6> rgb <0.3, 0.35, 0.5> }

// Hue in [0,1) to an RGB colour, going red -> yellow -> green -> cyan -> blue -> magenta.
#macro Hue(H)
  #local S = 6*(H - floor(H));
  #local R = min(1, max(0, abs(S - 3) - 1));
  #local G = min(1, max(0, 2 - abs(S - 2)));
  #local B = min(1, max(0, 2 - abs(S - 4)));
  rgb <R, G, B>
#end

#declare Steps = 36;
#declare I = 0;
#while (I < Steps)
  #declare A = I*25;                       // degrees around the column
  #declare P = vrotate(<2.2, 0.35 + I*0.13, 0>, y*A);
  sphere {
    P, 0.32
    pigment { Hue(I/Steps) }
    finish { ambient 0.05 diffuse 0.7 phong 0.6 phong_size 50 }
  }
  #declare I = I + 1;
#end

// The column: a tall stack of overlapping mirrored spheres merged into one solid.
merge {
  #for (K, 0, 10)
    sphere { <0, 0.5 + K*0.5, 0>, 0.55 }
  #end
  pigment { rgb 0.1 }
  finish { ambient 0 diffuse 0.2 specular 0.8 roughness 0.01 reflection 0.7 }
}

#declare Stream = seed(2718);
#for (K, 1, 160)
  #declare Rad = 0.04 + 0.1*rand(Stream);
  #declare Pos = <-6 + 12*rand(Stream), Rad, -3 + 8*rand(Stream)>;
  #if (vlength(Pos*<1, 0, 1>) > 2.8)
    sphere { Pos, Rad pigment { rgb 0.35 + 0.4*rand(Stream) } }
  #end
#end

plane { y, 0 pigment { rgb <0.55, 0.5, 0.45> } finish { diffuse 0.8 } }

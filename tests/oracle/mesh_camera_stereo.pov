// Tests: mesh_camera distribution 2: two meshes side by side, the left and right halves of the image (each half's face index runs on with the image's x, as POV-Ray's does).
#version 3.7;
global_settings { assumed_gamma 1 }
#declare W = image_width; #declare H = image_height;
#macro Eye(Dx)
  mesh {
    #local J = 0;
    #while (J < H)
      #local I = 0;
      #while (I < W / 2)
        #local D = vnormalize(<((I + 0.5) / (W / 2) - 0.5) * 0.8, (0.5 - (J + 0.5) / H) * 0.6, 1>);
        #local A = vnormalize(vcross(y, D));
        #local B = vcross(D, A);
        #local C = D * 0.2 + Dx * x;
        triangle { C - 0.001 * A - 0.001 * B, C + 0.001 * B, C + 0.001 * A - 0.001 * B }
        #local I = I + 1;
      #end
      #local J = J + 1;
    #end
  }
#end
#declare L = Eye(-0.3);
#declare R = Eye(0.3);
camera { mesh_camera { 1 2 mesh { L translate <0, 1, -5> } mesh { R translate <0, 1, -5> } } }
light_source { <3, 6, -6> rgb 1 }
sphere { <0.5, 0.8, 0>, 1.1 pigment { checker rgb <1, 0.3, 0.2> rgb <0.2, 0.4, 1> scale 0.3 } finish { phong 0.6 } }
box { <-2.5, 0, -0.6>, <-1.2, 1.4, 0.6> pigment { rgb <0.9, 0.8, 0.3> } rotate 20 * y }
plane { y, -0.2 pigment { checker rgb 0.9 rgb 0.3 } }
background { rgb <0.4, 0.6, 0.9> }

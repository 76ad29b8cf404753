// Tests: mesh_camera distribution 0: one face per pixel in the order given (the last rows have no face: black, transmit 1), rays along each face's normal from its centroid, moved by location.z, a transformed mesh.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare W = image_width; #declare H = image_height;
#declare Fan = mesh {
  #declare J = 0;
  #while (J < H - 3)
    #declare I = 0;
    #while (I < W)
      #declare D = vnormalize(<(I + 0.5) / W - 0.5, (0.5 - (J + 0.5) / H) * 0.75, 0.9>);
      #declare A = vnormalize(vcross(y, D));
      #declare B = vcross(D, A);
      #declare C = D * 0.2;
      triangle { C - 0.001 * A - 0.001 * B, C + 0.001 * B, C + 0.001 * A - 0.001 * B }
      #declare I = I + 1;
    #end
    #declare J = J + 1;
  #end
}
camera { mesh_camera { 1 0 mesh { Fan rotate 8 * y translate <0.2, 1, -5> } } location <0, 0, 0.05> }
light_source { <3, 6, -6> rgb 1 }
sphere { <0.5, 0.8, 0>, 1.1 pigment { checker rgb <1, 0.3, 0.2> rgb <0.2, 0.4, 1> scale 0.3 } finish { phong 0.6 } }
box { <-2.5, 0, -0.6>, <-1.2, 1.4, 0.6> pigment { rgb <0.9, 0.8, 0.3> } rotate 20 * y }
plane { y, -0.2 pigment { checker rgb 0.9 rgb 0.3 } }
background { rgb <0.4, 0.6, 0.9> }

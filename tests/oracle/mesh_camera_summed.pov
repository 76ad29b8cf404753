// Tests: mesh_camera distribution 1: two rays per pixel over the faces of two meshes summed (ray k takes face pixel + k * total, across the meshes' boundary), a maximum ray distance, direction.z below 0 turning every ray round.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare W = image_width; #declare H = image_height;
#macro Grid(J0, J1, Dx)
  mesh {
    #local J = J0;
    #while (J < J1)
      #local I = 0;
      #while (I < W)
        #local X = ((I + 0.5) / W - 0.5) * 4 + Dx;
        #local Y = (0.5 - (mod(J, H) + 0.5) / H) * 3;
        // faces look along -z; the camera turns them to +z
        triangle { <X - 0.01, Y - 0.01, 0>, <X + 0.01, Y - 0.01, 0>, <X, Y + 0.01, 0> }
        #local I = I + 1;
      #end
      #local J = J + 1;
    #end
  }
#end
#declare A = Grid(0, H + H / 2, 0);
#declare B = Grid(H / 2, H, 0.03);
camera { mesh_camera { 2 1 7.5 mesh { A translate <0, 1.2, -5> } mesh { B translate <0, 1.2, -5> } } direction <0, 0, -1> }
light_source { <3, 6, -6> rgb 1 }
sphere { <0.5, 0.8, 0>, 1.1 pigment { checker rgb <1, 0.3, 0.2> rgb <0.2, 0.4, 1> scale 0.3 } finish { phong 0.6 } }
box { <-2.5, 0, -0.6>, <-1.2, 1.4, 0.6> pigment { rgb <0.9, 0.8, 0.3> } rotate 20 * y }
plane { z, 3 pigment { checker rgb 0.9 rgb 0.3 } }
background { rgb <0.4, 0.6, 0.9> }

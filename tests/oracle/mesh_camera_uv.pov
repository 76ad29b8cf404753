// Tests: mesh_camera distribution 3 (texture baking): the pixel's uv found in a mesh2's uv_vectors through POV-Ray's 10 by 10 grid, the ray from that point of the face, smooth vertex normals, location.z lifting the origin off the surface and direction.z below 0 turning the ray back onto it.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare N = 24;
#declare Tube = mesh2 {
  vertex_vectors { 2 * (N + 1)
    #declare I = 0;
    #while (I <= N)
      #declare A = I / N * 2 * pi;
      <cos(A), -1, sin(A)>, <cos(A), 1, sin(A)>,
      #declare I = I + 1;
    #end
  }
  normal_vectors { 2 * (N + 1)
    #declare I = 0;
    #while (I <= N)
      #declare A = I / N * 2 * pi;
      <cos(A), 0, sin(A)>, <cos(A), 0, sin(A)>,
      #declare I = I + 1;
    #end
  }
  uv_vectors { 2 * (N + 1)
    #declare I = 0;
    #while (I <= N)
      <I / N, 0>, <I / N, 1>,
      #declare I = I + 1;
    #end
  }
  face_indices { 2 * N
    #declare I = 0;
    #while (I < N)
      <2 * I, 2 * I + 1, 2 * I + 2>, <2 * I + 1, 2 * I + 3, 2 * I + 2>,
      #declare I = I + 1;
    #end
  }
}
camera { mesh_camera { 1 3 mesh2 { Tube scale <1.2, 1.5, 1.2> } smooth } location <0, 0, 0.3> direction <0, 0, -1> }
light_source { <3, 6, -6> rgb 1 }
cylinder { -2 * y, 2 * y, 1.2
  pigment { gradient y color_map { [0 rgb <1, 0.3, 0.2>] [0.5 rgb <0.2, 0.4, 1>] [1 rgb <1, 0.3, 0.2>] } scale 0.7 }
  finish { ambient 0.3 } }
sphere { <0, 0, 0>, 0.5 pigment { rgb 1 } }
background { rgb <0.4, 0.6, 0.9> }

// Tests: sphere_sweep with b_spline (the uniform cubic B-spline, which passes near but not through
// its spheres), its ends, a long curve of many segments built in a #while loop, and a rotated,
// moved copy; shadows on the floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 3.1, -8.3> look_at <0.07, 0.41, 0> angle 50 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.53 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
sphere_sweep { b_spline 7,
  <-4.1, 0.1, 0>, 0.3, <-3.1, -1.0, 0.2>, 0.5, <-1.2, 1.6, 1.1>, 0.3, <0.1, 0.05, -0.9>, 0.9,
  <1.6, 2.0, 0.1>, 0.2, <3.1, 0.1, 0.9>, 0.7, <4.0, 1.0, 0.0>, 0.4
  pigment { rgb <0.3, 1, 0.3> } finish { phong 0.6 phong_size 30 }
  rotate 20 * y translate <0.2, 0, 0.5>
}
#declare N = 24;
sphere_sweep { b_spline N,
  #declare I = 0;
  #while (I < N)
    <0.9 * cos(I * 0.61), 0.09 * I - 1, 0.9 * sin(I * 0.61)>, 0.12 + 0.005 * I
    #declare I = I + 1;
  #end
  pigment { rgb <1, 0.5, 0.2> } finish { specular 0.4 }
  translate <-2.0, -0.3, -1.9>
}

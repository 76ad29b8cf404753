// Tests: spline { } of each kind (linear, quadratic, cubic, natural), S(t) inside and outside its range and S(t, kind), a declared spline extended, and a spline function in a pigment (language/splinefunction.pov's way).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.6, -7.1> look_at <0, 0.1, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 2.3, -3.3> rgb 0.4 }
#declare Pts = spline { linear_spline -1, <-2.5, -0.5, 0> 0, <-1, 1, 0.5> 1.5, <0.5, -0.3, 0> 2, <1.5, 0.8, -0.4> 3, <2.5, 0, 0.3> }
#declare Q = spline { Pts quadratic_spline }
#declare C = spline { Pts cubic_spline }
#declare N = spline { Pts natural_spline 3.5, <3, 1, 0.5> }
#declare Splines = array[4] { Pts, Q, C, N }
#declare Col = array[4] { <0.9, 0.2, 0.2>, <0.2, 0.8, 0.3>, <0.2, 0.4, 0.9>, <0.9, 0.8, 0.2> }
#declare K = 0;
#while (K < 4)
  #declare T = -1.3;
  #while (T < 3.8)
    #declare S = Splines[K];
    sphere { S(T) + <0, 0, K * 0.9>, 0.07 pigment { rgb Col[K] } }
    #declare T = T + 0.093;
  #end
  #declare K = K + 1;
#end
#declare T = -1.1;
#while (T < 3.2)
  sphere { Pts(T, natural_spline) - <0, 1.6, 0>, 0.06 pigment { rgb <0.9, 0.5, 0.9> } }
  sphere { C(T, linear_spline) - <0, 1.7, -0.5>, 0.05 pigment { rgb 0.9 } }
  #declare T = T + 0.117;
#end
#declare Ramp = function {
  spline { cubic_spline
    -0.5, <0.1, 0, 0>, 0, <0.1, 0, 0>, 0.3, <0.9, 0.2, 0>, 0.6, <0.3, 0.8, 0>, 1, <0.95, 0.1, 0>, 1.5, <0.95, 0.1, 0>
  }
}
plane { z, 3.5 pigment { function { Ramp(abs(x * 0.23 + 0.011)).x } color_map { [0 rgb <0.1, 0.1, 0.3>] [1 rgb <0.9, 0.8, 0.7>] } } }
plane { y, -2.6 pigment { function { Ramp(z * 0.2 + 0.5).y + Ramp(x * 0.1 + 0.5).x * 0.3 } } }

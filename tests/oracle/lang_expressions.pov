// Tests: expressions: operator precedence, ?:, comparisons, vector functions (vrotate, vcross, vnormalize, vlength, vdot), components, int/floor/mod/div/pow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -7.1> look_at <0, 0.6, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#declare A = 2 + 3*4 - 1/2;           // 13.5
#declare B = -2*-3 + pow(2, 3);       // 14
#declare V = vrotate(<2, 0, 0>, <0, 0, 90>);   // <0, 2, 0>
#declare W = vcross(x, y);            // z
#declare U = vnormalize(<3, 0, 4>);
sphere { <A - 15.5, 0.5, 0>, 0.5 pigment { rgb <U.x, U.z, 0.2> } }
sphere { <B - 14.8, V.y*0.3, W.z>, 0.4 pigment { rgb <0.2, 0.5, (A > B ? 0.1 : 0.9)> } }
sphere { <vlength(<1, 2, 2>) - 3, 0.6, 0.5>, 0.6*vdot(<1, 1, 0>, <0.5, 0.5, 9>) pigment { rgb <int(-1.5) + 1.8, floor(-1.5) + 2.6, mod(-7, 3) + 1.4> } }
sphere { <div(-7, 2) + 4.8, 0.45, -0.3>, 0.45 pigment { rgb <(1 | 0 & 0), (0 ? 2 : 0 ? 0.4 : 0.5), (1 = 1.0000000001)> } }
#declare Z3 = (<1, 2> + <1, 2, 3>).z;  // 3: the shorter vector is padded with 0
sphere { <Z3 - 0.5, 1.2, 1.5>, 0.5 pigment { rgb <0.3, 0.9*sqrt(0.64), abs(-0.7)> } }
plane { y, 0 pigment { rgb 0.7 } }

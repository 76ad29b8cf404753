// Tests: trace() and inside() on declared objects while parsing: spheres placed where rays meet a scaled sphere, a difference (whose subtracted part's normal trace flips, as POV-Ray inverts it) and an isosurface, each turned by the normal trace returns; a miss gives <0,0,0>; inside() picks a grid of points in a rotated box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 4.1, -6.3> look_at <0, 0.2, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 2.3, -3.3> rgb 0.4 }
#declare Ell = sphere { 0, 1 scale <1.3, 0.6, 0.9> translate <-1.9, 0, 0.3> }
#declare Cut = difference { box { -0.8, 0.8 } sphere { <0, 0.8, 0>, 0.6 } rotate <0, 17, 0> translate <0.2, 0, 0.4> }
#declare Iso = isosurface { function { x * x + y * y + z * z - 0.5 + 0.1 * sin(7 * x) } contained_by { box { -1, 1 } } max_gradient 3 translate <2.2, 0, 0.2> }
#declare Pins = union {
  #declare N = <0, 0, 0>;
  #declare I = 0;
  #while (I < 36)
    #declare A = I * 10 + 3;
    #declare O = vrotate(<0, 0, -3>, <0, A, 0>) + <0, 2.7, 0>;
    #declare Tgts = array[3] { Ell, Cut, Iso }
    #declare Cen = array[3] { <-1.9, 0, 0.3>, <0.2, 0, 0.4>, <2.2, 0, 0.2> }
    #declare K = 0;
    #while (K < 3)
      #declare P = trace(Tgts[K], O + Cen[K], Cen[K] + <0.1, -0.2, 0.05> - (O + Cen[K]), N);
      #if (vlength(N) > 0)
        cylinder { P, P + N * 0.35, 0.03 pigment { rgb <0.9, 0.8 * (K = 1), 0.2> } }
        sphere { P + N * 0.35, 0.06 pigment { rgb <0.2, 0.5, 0.9> } }
      #end
      #declare K = K + 1;
    #end
    #declare I = I + 1;
  #end
}
object { Ell pigment { rgb <0.8, 0.3, 0.3> } }
object { Cut pigment { rgb <0.3, 0.8, 0.4> } }
object { Iso pigment { rgb <0.5, 0.5, 0.8> } }
object { Pins }
// a ray that misses gives the origin and a zero normal
#declare N = <1, 1, 1>;
#declare M = trace(Ell, <10, 10, 10>, <0, 1, 0>, N);
sphere { M + <0, 1.6, 0>, 0.15 + vlength(N) pigment { rgb <0.9, 0.9, 0.2> } }
#declare B = box { -0.5, 0.5 rotate <0, 33, 21> translate <0, 0, -2> }
#declare X = -1;
#while (X <= 1)
  #declare Z = -3;
  #while (Z <= -1)
    #if (inside(B, <X, 0.1, Z>))
      sphere { <X, 0.1, Z>, 0.05 pigment { rgb <0.9, 0.5, 0.1> } }
    #end
    #declare Z = Z + 0.137;
  #end
  #declare X = X + 0.137;
#end
plane { y, -0.6 pigment { rgb 0.7 } }

// Tests: lathe with each spline kind (linear, quadratic, cubic, Bezier; a closed outline and an
// open curve seen from inside), sor closed and open, seen from above so caps and inner walls show.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
lathe { linear_spline 5, <0.2, -1>, <0.9, -0.8>, <0.7, 0.5>, <0.3, 0.6>, <0.2, -1>
	pigment { rgb <1, 0.35, 0.2> } translate <-2.4, 0, 1.1> }
lathe { quadratic_spline 6, <0, -1.2>, <0.1, -1>, <0.8, -0.5>, <0.5, 0.2>, <0.7, 0.6>, <0.9, 1>
	pigment { rgb <0.3, 0.8, 0.35> } translate <-0.3, 0, 1.3> }
lathe { cubic_spline 7, <0, -1.3>, <0.01, -1>, <0.7, -0.7>, <0.4, 0>, <0.6, 0.5>, <0.2, 0.7>, <0, 1>
	pigment { rgb <0.35, 0.4, 1> } translate <1.9, 0, 1.2> }
lathe { bezier_spline 8, <0, -0.8>, <0.9, -0.8>, <0.9, 0>, <0.4, 0.1>,
	<0.4, 0.1>, <0.2, 0.2>, <0.6, 0.7>, <0, 0.7>
	pigment { rgb <0.9, 0.5, 0.9> } rotate x * -25 translate <-1.9, -0.2, -1.3> }
sor { 6, <0, -0.5>, <0.5, -0.3>, <0.7, 0>, <0.4, 0.4>, <0.6, 0.8>, <0.6, 1.1>
	pigment { rgb <0.9, 0.8, 0.3> } translate <0.1, -0.7, -1.2> }
sor { 5, <0.3, -0.6>, <0.5, -0.4>, <0.3, 0.1>, <0.6, 0.7>, <0.8, 0.9> open
	pigment { rgb <0.4, 0.9, 0.9> } rotate <-20, 10, 0> translate <2.0, -0.3, -1.3> }

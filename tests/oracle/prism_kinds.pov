// Tests: prism with each spline kind (linear with a hole, quadratic, cubic, Bezier), linear and
// conic sweeps, an open prism, caps seen from above and below, a linear prism POV-Ray closes itself.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
prism { linear_sweep linear_spline -0.5, 0.6, 10,
	<-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>,
	<-0.4, -0.4>, <0.4, -0.4>, <0.4, 0.4>, <-0.4, 0.4>, <-0.4, -0.4>
	pigment { rgb <1, 0.35, 0.2> } rotate y * 21 scale 0.6 translate <-2.4, 0, 1.1> }
prism { quadratic_spline 0, 0.8, 9,
	<0, 0>, <1, 0>, <0.7, 0.7>, <0, 1>, <-0.7, 0.7>, <-1, 0>, <0, -1.2>, <1, 0>, <0.7, 0.7>
	pigment { rgb <0.3, 0.8, 0.35> } scale 0.8 translate <-0.5, -0.6, 1.3> }
prism { cubic_spline -0.2, 0.9, 8,
	<-1, -0.5>, <0, -1>, <1, -0.3>, <0.6, 0.9>, <-0.8, 0.6>, <0, -1>, <1, -0.3>, <0.6, 0.9>
	pigment { rgb <0.35, 0.4, 1> } scale 0.8 translate <1.6, -0.5, 1.2> }
prism { bezier_spline 0.1, 0.7, 8,
	<0, 1>, <1.2, 1>, <1, -0.5>, <0, -0.8>, <0, -0.8>, <-1, -0.5>, <-1.2, 1>, <0, 1>
	pigment { rgb <0.9, 0.5, 0.9> } rotate x * -20 translate <-1.9, -0.2, -1.3> }
prism { conic_sweep linear_spline 0.35, 1, 5, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>
	pigment { rgb <0.9, 0.8, 0.3> } rotate x * 180 translate <0.1, 0.3, -1.2> }
prism { linear_spline -0.9, 0.4, 4, <-0.5, -0.3>, <0.5, -0.4>, <0.1, 0.6>, <-0.3, 0.5> open
	pigment { rgb <0.4, 0.9, 0.9> } rotate <30, 10, 0> translate <2.1, 0, -1.3> }

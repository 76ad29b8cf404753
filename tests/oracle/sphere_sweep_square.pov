// Tests: sphere_sweep linear segments met by rays exactly square to them (the camera looks along
// z and a segment runs along x = -y, so every pixel with x = y in the image plane has a ray with
// no component along it, whose envelope root is double): the disc of such pixels must not show
// a crack. Also a segment along the view direction, seen end on.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
background { rgb <0.6, 0.7, 0.9> }
sphere_sweep { linear_spline 4, <-5, -5, 0>, 0.1, <-5, 5, 0>, 1, <5, -5, 0>, 1, <5, 5, 0>, 0.1
  pigment { rgb <1, 0.6, 0.2> } finish { phong 0.5 }
  scale 0.3 translate <1.1, 1.2, 1>
}
sphere_sweep { linear_spline 2, <-1.6, -0.9, 0.5>, 0.3, <-1.6, -0.9, 3>, 0.5
  pigment { rgb <0.3, 0.6, 1> }
}

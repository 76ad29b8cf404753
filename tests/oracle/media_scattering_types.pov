// Tests: the five scattering types (isotropic, Mie hazy, Mie murky, Rayleigh, Henyey-Greenstein with eccentricity) and extinction, lit by a point light and a spotlight seen against the light, method 3.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -8> look_at <0, 1.2, 0> right x*4/3 }
light_source { <0, 6, 6> rgb 1.5 }
light_source { <-3, 5, -2> rgb <1, 0.8, 0.6> spotlight point_at <0, 0.5, 0> radius 14 falloff 24 tightness 3 }
plane { y, 0 pigment { checker rgb 0.6 rgb 0.2 } }
#macro Ball(X, Y, M)
  sphere { <X, Y, 0>, 0.75 pigment { rgbt 1 } hollow interior { media { M } } }
#end
Ball(-2.4, 0.8, media { scattering { 1, 0.5 } })
Ball(-0.8, 0.8, media { scattering { 2, 0.4 } })
Ball(0.8, 0.8, media { scattering { 3, 0.4 } })
Ball(2.4, 0.8, media { scattering { 4, <0.3, 0.45, 0.6> } })
Ball(-0.8, 2.4, media { scattering { 5, 0.4 eccentricity 0.7 } })
Ball(0.8, 2.4, media { scattering { 5, <0.5, 0.4, 0.3> eccentricity -0.4 extinction 0.3 } absorption 0.2 })

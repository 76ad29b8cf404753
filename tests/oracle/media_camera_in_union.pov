// Tests: a camera inside a media container that sits in a union: the union is split into the scene's tree, and the rays start inside the child sphere's interior (not the union's), so the media in front of everything is drawn.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 }
light_source { <0, 100, 0> rgb 3 }
union {
  sphere { <1, 0, 0>, 0.6 pigment { rgb <1, 0.6, 0.3> } }
  sphere { 0, 1 scale 50 hollow
    texture { pigment { rgbt 1 } finish { ambient 0 diffuse 0 } }
    interior { media { scattering { 5, 0.03 eccentricity 0.5 } absorption 0.01 intervals 2 method 3 } }
  }
  scale 2
}

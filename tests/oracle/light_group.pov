// Tests: light_group: its lights light only its objects, global lights reach them only with global_lights, nested groups (the inner group's lights only, the outer group decides global_lights), a group without lights, shadows from any object on a group light's rays, a translated group moving its light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5.2, -7.3> look_at <0, 0.6, 0.4> }
light_source { <-4.3, 7.1, -3.9> rgb <0.5, 0.55, 0.6> }
plane { y, 0 pigment { rgb 0.8 } }
// a red light for the left sphere only, no global light on it
light_group {
  light_source { <-6.1, 2.3, -2.2> rgb <1, 0.3, 0.2> }
  sphere { <-2.6, 0.7, 0.3>, 0.7 pigment { rgb 1 } }
}
// a blue light and the global light, moved together with the sphere
light_group {
  light_source { <3.1, 4.2, -3.3> rgb <0.2, 0.4, 1> }
  sphere { <0, 0.6, 0>, 0.6 pigment { rgb 1 } finish { phong 0.6 } }
  translate <-0.9, 0, 1.1>
  global_lights
}
// nested: the inner spheres see the inner green light only, and the
// global light because the outer group says so; the outer box sees the
// yellow light and the global one
light_group {
  light_source { <4.7, 3.1, 0.2> rgb <1, 0.9, 0.2> }
  box { <1.4, 0, 1.6>, <2.5, 1.1, 2.7> pigment { rgb 1 } }
  light_group {
    light_source { <0.3, 3.6, -4.1> rgb <0.2, 1, 0.3> }
    sphere { <1.9, 0.45, -0.4>, 0.45 pigment { rgb 1 } }
    sphere { <0.9, 0.3, -1.3>, 0.3 pigment { rgb 1 } }
    global_lights off
  }
  global_lights on
}
// a group without lights: nothing but ambient
light_group {
  sphere { <-1.3, 0.35, -1.9>, 0.35 pigment { rgb 1 } finish { ambient 0.3 } }
}
// a global object shadowing a group light's rays
box { <-4.6, 0, -1.6>, <-4.3, 1.9, 0.5> pigment { rgb <0.9, 0.8, 0.7> } }

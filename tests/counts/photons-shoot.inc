// snell-test: +W40 +H30
// The base of photons-load.cnt: the scene whose photons it loads, shooting
// them itself.
#include "../oracle/photons_media.pov"

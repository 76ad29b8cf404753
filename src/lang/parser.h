/* parser.h: scene file -> Scene. The front end (lexer.c, directive.c,
 * expr.c, parser.c) sits behind this one call. */
#ifndef SNELL_PARSER_H
#define SNELL_PARSER_H

#include "geometry/scene.h"
#include "io/options.h"

/* Parse the scene named by opt->input, with opt's library paths,
 * declares, clock and image size visible to the scene. On a syntax or
 * semantic error the message has been printed (diag.h) and NULL is
 * returned; nothing else is left allocated. */
Scene *parse_scene(const Options *opt);

#endif

# Which assignment `shadergrade check` grades this repository against.
assignment: angel-phong-reflect

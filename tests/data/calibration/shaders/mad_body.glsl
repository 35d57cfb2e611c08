// Included with angle brackets by include_folder.frag: found only through an include folder.
vec4 Mad(vec4 x, vec4 k, vec4 v) { return x * k + v; }

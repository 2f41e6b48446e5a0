// Depth only (the ghosts' first pass): no colour is written, so none is computed — on llvmpipe
// a colour-masked pass with the full lighting shader still pays for the lighting.
void main() {}

// A tiny built-in 5x7 bitmap font for labelling the contact sheet (upper case, digits and a
// little punctuation; lower case is drawn as upper case).
#ifndef PIXLIT_DEMO_FONT_H
#define PIXLIT_DEMO_FONT_H

#include <cstdint>

namespace demo {

// Draws text into an RGBA8 image at (x, y) (top-left), each glyph scaled by `scale`, with a
// one-pixel dark outline so that it reads on any background. Clipped to the image.
void draw_text(std::uint8_t* rgba, int width, int height, int stride, int x, int y, const char* text,
               int scale, std::uint32_t rgb);

}  // namespace demo

#endif

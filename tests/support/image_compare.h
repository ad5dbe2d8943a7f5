// Image comparison and guard-buffer helpers shared by every test suite.
#ifndef PIXLIT_TESTS_IMAGE_COMPARE_H
#define PIXLIT_TESTS_IMAGE_COMPARE_H
#endif

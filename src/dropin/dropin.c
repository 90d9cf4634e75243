/* The drop-in libraries are made of Facet's gl and glu modules (CMakeLists.txt beside this
 * file); a shared library needs a source of its own, and this is it. */
typedef int facet_dropin_unit;

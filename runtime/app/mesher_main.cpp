// mesher: the command-line program. Grows with the pipeline stages.
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--version")) {
      std::printf("mesher %s\n", MESHER_VERSION);
      return 0;
    }
  }
  std::fprintf(stderr, "mesher: no meshing stage is built yet; see README.md\n");
  return 2;
}

// test_read_obj.cpp: OBJ polygons, index forms and exact numbers (read_obj.cpp).
#include "test_mesh_io.h"

TEST_CASE("mesh io: OBJ with polygons, negative indices and v/vt/vn forms") {
  TempDir tmp("mesh_obj");
  const std::string path = tmp / "cube.obj";
  std::string s = "# a cube\nmtllib cube.mtl\no cube\n";
  for (int i = 0; i < 8; ++i)
    s += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) +
         " 0.5 0.5 0.5\n";
  s += "vt 0 0\nvn 0 0 1\ng faces\nusemtl x\ns off\n";
  s += "f 1/1/1 3/1/1 4/1/1 2/1/1\n";  // 1-based absolute, v/vt/vn
  s += "f -4//1 -3//1 -1//1 -2//1\n";  // relative: 5 6 8 7
  s += "f 1 2 6 5 # comment\n";
  s += "f\t3 7 8 4\r\n";
  s += "f 1/1 5/1 7/1 3/1\n";
  s += "f 2 4 8 6\n";
  s += "l 1 2\np 3\n";
  writeBytes(path, s);
  checkClosedSolid(loadMesh(path), 12, 8, 1.0);
}

TEST_CASE("mesh io: OBJ numbers are read exactly as from_chars reads them") {
  // The readers' fast decimal path must give the correctly rounded double for every
  // spelling: short and long mantissas, exponents, signs, leading and trailing zeros.
  std::mt19937_64 rng(11);
  std::vector<std::string> words = {"0",
                                    "-0",
                                    "+0",
                                    "0.0",
                                    "-0.0",
                                    "5.",
                                    ".5",
                                    "-.5",
                                    "1e5",
                                    "1E+05",
                                    "1e-5",
                                    "2.5e-3",
                                    "1e11",
                                    "1e-22",
                                    "1e-23",
                                    "9007199254740993e-7",
                                    "9007199254740992.5e-8",
                                    "12345678901234567890e-12",
                                    "0.000000000000000000001234",
                                    "74.009689",
                                    "-141.96391",
                                    "1234567890123456789e-10",
                                    "0.1",
                                    "0.3",
                                    "1e-308",
                                    "1.7976931348623157e-300",
                                    "4.9e-324",
                                    "123456789012.5",
                                    "00000000000000000000000000001.25",
                                    "1.00000000000000000000000000000",
                                    "3.14159265358979323846264338327950288"};
  for (int i = 0; i < 3000; ++i) {
    char buf[64];
    const double v = std::ldexp(double(rng() >> 11), int(rng() % 80) - 115) * ((rng() & 1) ? 1 : -1);
    const int prec = 1 + int(rng() % 19);
    std::snprintf(buf, sizeof buf, (rng() & 1) ? "%.*g" : "%.*f", prec, v);
    words.push_back(buf);
  }
  std::string obj;
  for (size_t i = 0; i < words.size(); ++i)
    obj += "v " + words[i] + " " + words[(i + 1) % words.size()] + " " + std::to_string(i) + "\n";
  for (size_t i = 0; i + 2 < words.size(); i += 3)
    obj += "f " + std::to_string(i + 1) + " " + std::to_string(i + 2) + " " + std::to_string(i + 3) + "\n";
  TempDir tmp("mesh_numbers");
  const std::string path = tmp / "numbers.obj";
  writeBytes(path, obj);
  const Mesh m = loadMeshSoup(path);
  REQUIRE(m.V.size() == words.size());
  size_t bad = 0;
  for (size_t i = 0; i < words.size(); ++i) {
    double want = 0;
    const std::string& w = words[i][0] == '+' ? words[i].substr(1) : words[i];
    std::from_chars(w.data(), w.data() + w.size(), want);
    if (std::memcmp(&want, &m.V[i].x, sizeof want) != 0) {
      ++bad;
      MESSAGE("'", words[i], "' read as ", m.V[i].x, ", from_chars gives ", want);
    }
  }
  CHECK(bad == 0);
}

// Principal-direction fields read from CSV: any column order, directions normalised, and every bad
// value named with its file, line and column.
#include "forcegrid/io/field_readers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "forcegrid/core/errors.h"

namespace forcegrid {
namespace {

std::string write(const std::string& name, const std::string& text) {
  std::string path = (std::filesystem::path(::testing::TempDir()) / ("field_" + name + ".csv")).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& name, const std::string& text) {
  try {
    read_principal_directions(write(name, text));
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(FieldReader, ReadsColumnsByNameAndNormalisesDirections) {
  PrincipalDirections f = read_principal_directions(write("ok",
                                                          "d2x,d2y,d2z,N1,x,y,z,d1x,d1y,d1z,isotropic\n"
                                                          "0,2,0,5.0,1.5,2.5,3.5,3,0,0,0\n"
                                                          "0,0,0,1.0,0,0,0,0,0,0,1\n"));
  ASSERT_EQ(f.xyz.size(), 2u);
  EXPECT_EQ(f.xyz[0], Vec3(1.5, 2.5, 3.5));
  EXPECT_EQ(f.d1[0], Vec3::UnitX());
  EXPECT_EQ(f.d2[0], Vec3::UnitY());
  EXPECT_FALSE(f.isotropic[0]);
  EXPECT_TRUE(f.isotropic[1]);
}

TEST(FieldReader, BadInputNamesFileLineAndColumn) {
  std::string e = error_of("nocol", "x,y,z,d1x,d1y,d1z,d2x,d2y\n");
  EXPECT_NE(e.find("field_nocol.csv:1: no column 'd2z'"), std::string::npos) << e;
  e = error_of("nan", "x,y,z,d1x,d1y,d1z,d2x,d2y,d2z\n0,0,0,1,0,0,0,1,0\n0,0,nan,1,0,0,0,1,0\n");
  EXPECT_NE(e.find("field_nan.csv:3: 'z' = 'nan' is not a finite number"), std::string::npos) << e;
  e = error_of("short", "x,y,z,d1x,d1y,d1z,d2x,d2y,d2z\n0,0,0,1,0\n");
  EXPECT_NE(e.find(":2: row has no value for 'd1z'"), std::string::npos) << e;
  e = error_of("iso", "x,y,z,d1x,d1y,d1z,d2x,d2y,d2z,isotropic\n0,0,0,1,0,0,0,1,0,yes\n");
  EXPECT_NE(e.find(":2: 'isotropic' = 'yes' must be 0 or 1"), std::string::npos) << e;
  e = error_of("empty", "x,y,z,d1x,d1y,d1z,d2x,d2y,d2z\n");
  EXPECT_NE(e.find("no rows after the header"), std::string::npos) << e;
  EXPECT_THROW(read_principal_directions("/nonexistent/stress.csv"), InvalidInput);
}

}  // namespace
}  // namespace forcegrid

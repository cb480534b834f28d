// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "point_cloud.h"


#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/util/endian.h"
#include "colmap/util/logging.h"

#include <cstring>
#include <fstream>
#include <sstream>

namespace colmap {
namespace dvp_eval {
namespace {

enum class ScalarType { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32,
                        kFloat32, kFloat64 };

struct PlyProperty {
  std::string name;
  ScalarType type = ScalarType::kFloat32;
  bool is_list = false;
  ScalarType count_type = ScalarType::kUInt8;
};

struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
};

ScalarType ParseScalarType(const std::string& name, const std::string& path) {
  if (name == "char" || name == "int8") return ScalarType::kInt8;
  if (name == "uchar" || name == "uint8") return ScalarType::kUInt8;
  if (name == "short" || name == "int16") return ScalarType::kInt16;
  if (name == "ushort" || name == "uint16") return ScalarType::kUInt16;
  if (name == "int" || name == "int32") return ScalarType::kInt32;
  if (name == "uint" || name == "uint32") return ScalarType::kUInt32;
  if (name == "float" || name == "float32") return ScalarType::kFloat32;
  if (name == "double" || name == "float64") return ScalarType::kFloat64;
  LOG(FATAL_THROW) << path << ": unknown PLY property type '" << name
                   << "'; write the cloud with standard PLY scalar types.";
  return ScalarType::kFloat32;
}

size_t ScalarSize(ScalarType type) {
  switch (type) {
    case ScalarType::kInt8:
    case ScalarType::kUInt8:
      return 1;
    case ScalarType::kInt16:
    case ScalarType::kUInt16:
      return 2;
    case ScalarType::kInt32:
    case ScalarType::kUInt32:
    case ScalarType::kFloat32:
      return 4;
    case ScalarType::kFloat64:
      return 8;
  }
  return 0;
}

template <typename T>
double LoadAs(const char* data, bool big_endian) {
  T value;
  std::memcpy(&value, data, sizeof(T));
  value = big_endian ? BigEndianToNative(value) : LittleEndianToNative(value);
  return static_cast<double>(value);
}

double LoadScalar(const char* data, ScalarType type, bool big_endian) {
  switch (type) {
    case ScalarType::kInt8:
      return LoadAs<int8_t>(data, big_endian);
    case ScalarType::kUInt8:
      return LoadAs<uint8_t>(data, big_endian);
    case ScalarType::kInt16:
      return LoadAs<int16_t>(data, big_endian);
    case ScalarType::kUInt16:
      return LoadAs<uint16_t>(data, big_endian);
    case ScalarType::kInt32:
      return LoadAs<int32_t>(data, big_endian);
    case ScalarType::kUInt32:
      return LoadAs<uint32_t>(data, big_endian);
    case ScalarType::kFloat32:
      return LoadAs<float>(data, big_endian);
    case ScalarType::kFloat64:
      return LoadAs<double>(data, big_endian);
  }
  return 0.0;
}

PlyHeader ReadHeader(std::istream* file, const std::string& path) {
  PlyHeader header;
  std::string line;
  THROW_CHECK(std::getline(*file, line) && line.rfind("ply", 0) == 0)
      << path << ": not a PLY file (first line must be 'ply').";
  bool has_format = false;
  while (true) {
    THROW_CHECK(std::getline(*file, line))
        << path << ": PLY header has no 'end_header' line.";
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream tokens(line);
    std::string keyword;
    tokens >> keyword;
    if (keyword == "end_header") break;
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") {
      continue;
    }
    if (keyword == "format") {
      std::string format;
      tokens >> format;
      if (format == "ascii") {
        header.format = PlyFormat::kAscii;
      } else if (format == "binary_little_endian") {
        header.format = PlyFormat::kBinaryLittleEndian;
      } else if (format == "binary_big_endian") {
        header.format = PlyFormat::kBinaryBigEndian;
      } else {
        LOG(FATAL_THROW) << path << ": unknown PLY format '" << format << "'.";
      }
      has_format = true;
    } else if (keyword == "element") {
      PlyElement element;
      long long count = -1;
      tokens >> element.name >> count;
      THROW_CHECK(!tokens.fail() && count >= 0)
          << path << ": malformed PLY line '" << line << "'.";
      element.count = static_cast<size_t>(count);
      header.elements.push_back(element);
    } else if (keyword == "property") {
      THROW_CHECK(!header.elements.empty())
          << path << ": PLY property before any element: '" << line << "'.";
      PlyProperty property;
      std::string type;
      tokens >> type;
      if (type == "list") {
        std::string count_type, item_type;
        tokens >> count_type >> item_type;
        property.is_list = true;
        property.count_type = ParseScalarType(count_type, path);
        property.type = ParseScalarType(item_type, path);
      } else {
        property.type = ParseScalarType(type, path);
      }
      tokens >> property.name;
      THROW_CHECK(!tokens.fail())
          << path << ": malformed PLY line '" << line << "'.";
      header.elements.back().properties.push_back(property);
    } else {
      LOG(FATAL_THROW) << path << ": unknown PLY header line '" << line
                       << "'.";
    }
  }
  THROW_CHECK(has_format) << path << ": PLY header has no 'format' line.";
  return header;
}

// Indices into an element's properties of the fields we keep; -1 if absent.
struct VertexFields {
  int xyz[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};
};

VertexFields FindVertexFields(const PlyElement& element,
                              const std::string& path) {
  VertexFields fields;
  const char* xyz_names[3] = {"x", "y", "z"};
  const char* normal_names[3] = {"nx", "ny", "nz"};
  for (int i = 0; i < static_cast<int>(element.properties.size()); ++i) {
    const PlyProperty& property = element.properties[i];
    for (int d = 0; d < 3; ++d) {
      if (property.name == xyz_names[d]) fields.xyz[d] = i;
      if (property.name == normal_names[d]) fields.normal[d] = i;
    }
  }
  for (int d = 0; d < 3; ++d) {
    THROW_CHECK_GE(fields.xyz[d], 0)
        << path << ": PLY vertex element has no property '" << xyz_names[d]
        << "'.";
    THROW_CHECK(!element.properties[fields.xyz[d]].is_list)
        << path << ": PLY vertex coordinate is a list property.";
  }
  return fields;
}

bool HasAll(const int (&indices)[3]) {
  return indices[0] >= 0 && indices[1] >= 0 && indices[2] >= 0;
}

void StoreVertex(const std::vector<double>& values,
                 const VertexFields& fields,
                 PointCloud* cloud) {
  cloud->points.emplace_back(values[fields.xyz[0]], values[fields.xyz[1]],
                             values[fields.xyz[2]]);
  if (HasAll(fields.normal)) {
    cloud->normals.emplace_back(values[fields.normal[0]],
                                values[fields.normal[1]],
                                values[fields.normal[2]]);
  }
}

void ReadBinaryElements(std::istream* file,
                        const PlyHeader& header,
                        const std::string& path,
                        PointCloud* cloud) {
  const bool big_endian = header.format == PlyFormat::kBinaryBigEndian;
  for (const PlyElement& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    VertexFields fields;
    if (is_vertex) {
      fields = FindVertexFields(element, path);
      cloud->points.reserve(element.count);
    }
    bool has_lists = false;
    size_t record_size = 0;
    for (const PlyProperty& property : element.properties) {
      has_lists |= property.is_list;
      record_size += ScalarSize(property.type);
    }
    std::vector<double> values(element.properties.size(), 0.0);
    if (!has_lists) {
      // Fixed-size records: read in blocks, the common case for big clouds.
      constexpr size_t kRecordsPerBlock = 1 << 16;
      std::vector<char> block;
      for (size_t begin = 0; begin < element.count;
           begin += kRecordsPerBlock) {
        const size_t num = std::min(kRecordsPerBlock, element.count - begin);
        block.resize(num * record_size);
        file->read(block.data(), static_cast<std::streamsize>(block.size()));
        THROW_CHECK(file->good())
            << path << ": PLY file ends inside element '" << element.name
            << "' (record " << begin << " of " << element.count
            << "); the file is truncated.";
        if (!is_vertex) continue;
        for (size_t r = 0; r < num; ++r) {
          const char* record = block.data() + r * record_size;
          for (size_t p = 0; p < element.properties.size(); ++p) {
            values[p] = LoadScalar(record, element.properties[p].type,
                                   big_endian);
            record += ScalarSize(element.properties[p].type);
          }
          StoreVertex(values, fields, cloud);
        }
      }
      continue;
    }
    char buffer[8];
    for (size_t r = 0; r < element.count; ++r) {
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        size_t num_items = 1;
        if (property.is_list) {
          file->read(buffer, ScalarSize(property.count_type));
          num_items = static_cast<size_t>(
              LoadScalar(buffer, property.count_type, big_endian));
        }
        for (size_t i = 0; i < num_items; ++i) {
          file->read(buffer, ScalarSize(property.type));
          values[p] = LoadScalar(buffer, property.type, big_endian);
        }
        THROW_CHECK(file->good())
            << path << ": PLY file ends inside element '" << element.name
            << "'; the file is truncated.";
      }
      if (is_vertex) StoreVertex(values, fields, cloud);
    }
  }
}

void ReadAsciiElements(std::istream* file,
                       const PlyHeader& header,
                       const std::string& path,
                       PointCloud* cloud) {
  for (const PlyElement& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    VertexFields fields;
    if (is_vertex) {
      fields = FindVertexFields(element, path);
      cloud->points.reserve(element.count);
    }
    std::vector<double> values(element.properties.size(), 0.0);
    for (size_t r = 0; r < element.count; ++r) {
      for (size_t p = 0; p < element.properties.size(); ++p) {
        size_t num_items = 1;
        if (element.properties[p].is_list) *file >> num_items;
        for (size_t i = 0; i < num_items; ++i) *file >> values[p];
        THROW_CHECK(!file->fail())
            << path << ": PLY ascii data ends or is not a number in element '"
            << element.name << "', record " << r << ".";
      }
      if (is_vertex) StoreVertex(values, fields, cloud);
    }
  }
}

template <typename T>
void AppendBinary(T value, bool big_endian, std::string* out) {
  value = big_endian ? NativeToBigEndian(value) : NativeToLittleEndian(value);
  out->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

}  // namespace

PointCloud ReadPly(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  THROW_CHECK(file.is_open())
      << path << ": cannot open the point cloud; check the path (the fused "
      << "cloud comes from `colmap stereo_fusion --output_path`).";
  const PlyHeader header = ReadHeader(&file, path);
  bool has_vertex = false;
  for (const PlyElement& element : header.elements) {
    has_vertex |= element.name == "vertex";
  }
  THROW_CHECK(has_vertex) << path << ": PLY file has no 'vertex' element.";
  PointCloud cloud;
  if (header.format == PlyFormat::kAscii) {
    ReadAsciiElements(&file, header, path, &cloud);
  } else {
    ReadBinaryElements(&file, header, path, &cloud);
  }
  return cloud;
}

void WritePly(const std::string& path,
              const PointCloud& cloud,
              const PlyFormat format) {
  THROW_CHECK(cloud.normals.empty() || cloud.HasNormals())
      << path << ": cloud has " << cloud.normals.size() << " normals for "
      << cloud.points.size() << " points.";
  const bool with_normals = cloud.HasNormals();
  std::ostringstream header;
  header << "ply\nformat "
         << (format == PlyFormat::kAscii                ? "ascii"
             : format == PlyFormat::kBinaryBigEndian ? "binary_big_endian"
                                                     : "binary_little_endian")
         << " 1.0\nelement vertex " << cloud.points.size()
         << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (with_normals) {
    header << "property float nx\nproperty float ny\nproperty float nz\n";
  }
  header << "end_header\n";
  std::string body = header.str();
  if (format == PlyFormat::kAscii) {
    std::ostringstream text;
    text.precision(9);
    for (size_t i = 0; i < cloud.points.size(); ++i) {
      const Eigen::Vector3f& p = cloud.points[i];
      text << p.x() << " " << p.y() << " " << p.z();
      if (with_normals) {
        const Eigen::Vector3f& n = cloud.normals[i];
        text << " " << n.x() << " " << n.y() << " " << n.z();
      }
      text << "\n";
    }
    body += text.str();
  } else {
    const bool big_endian = format == PlyFormat::kBinaryBigEndian;
    body.reserve(body.size() + cloud.points.size() * 24);
    for (size_t i = 0; i < cloud.points.size(); ++i) {
      for (int d = 0; d < 3; ++d) {
        AppendBinary(cloud.points[i][d], big_endian, &body);
      }
      if (with_normals) {
        for (int d = 0; d < 3; ++d) {
          AppendBinary(cloud.normals[i][d], big_endian, &body);
        }
      }
    }
  }
  mvs::dvp::WriteFileAtomically(path, body);
}

}  // namespace dvp_eval
}  // namespace colmap

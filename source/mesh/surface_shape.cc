// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/mesh/surface_shape.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace regolith::mesh
{
  namespace
  {
    using Triangle = std::array<dealii::Point<3>, 3>;

    std::vector<Triangle>
    read_obj(std::istream &in, const std::string &parameter)
    {
      std::vector<dealii::Point<3>> vertices;
      std::vector<Triangle>         triangles;
      std::string                   line;
      unsigned int                  number = 0;
      while (std::getline(in, line))
        {
          ++number;
          std::istringstream items(line);
          std::string        key;
          items >> key;
          if (key == "v")
            {
              dealii::Point<3> v;
              items >> v[0] >> v[1] >> v[2];
              check_input(!items.fail(),
                          parameter,
                          "line " + std::to_string(number) +
                            ": a vertex needs three coordinates");
              vertices.push_back(v);
            }
          else if (key == "f")
            {
              // "f a b c ...", each item "i", "i/t", "i//n" or "i/t/n";
              // negative indices count from the end.
              std::vector<int> corners;
              for (std::string item; items >> item;)
                {
                  const int i = std::stoi(item.substr(0, item.find('/')));
                  const int index =
                    i > 0 ? i - 1 : static_cast<int>(vertices.size()) + i;
                  check_input(index >= 0 &&
                                index < static_cast<int>(vertices.size()),
                              parameter,
                              "line " + std::to_string(number) +
                                ": vertex index " + std::to_string(i) +
                                " out of range");
                  corners.push_back(index);
                }
              check_input(corners.size() >= 3,
                          parameter,
                          "line " + std::to_string(number) +
                            ": a face needs at least three vertices");
              for (std::size_t j = 1; j + 1 < corners.size(); ++j)
                triangles.push_back({vertices[corners[0]],
                                     vertices[corners[j]],
                                     vertices[corners[j + 1]]});
            }
        }
      return triangles;
    }

    std::vector<Triangle>
    read_stl(const std::string &file, const std::string &parameter)
    {
      std::ifstream         in(file, std::ios::binary);
      std::string           text((std::istreambuf_iterator<char>(in)),
                       std::istreambuf_iterator<char>());
      std::vector<Triangle> triangles;
      // Binary: 80-byte header, uint32 count, 50 bytes per triangle.
      if (text.size() >= 84)
        {
          std::uint32_t count;
          std::memcpy(&count, text.data() + 80, 4);
          if (text.size() == 84 + 50 * static_cast<std::size_t>(count))
            {
              for (std::uint32_t t = 0; t < count; ++t)
                {
                  Triangle triangle;
                  for (unsigned int c = 0; c < 3; ++c)
                    for (unsigned int d = 0; d < 3; ++d)
                      {
                        float value;
                        std::memcpy(&value,
                                    text.data() + 84 + 50 * t + 12 + 12 * c +
                                      4 * d,
                                    4);
                        triangle[c][d] = value;
                      }
                  triangles.push_back(triangle);
                }
              return triangles;
            }
        }
      // ASCII: "vertex x y z" lines, three per facet.
      std::istringstream  lines(text);
      std::vector<double> corner;
      for (std::string word; lines >> word;)
        if (word == "vertex")
          {
            double x, y, z;
            lines >> x >> y >> z;
            check_input(!lines.fail(),
                        parameter,
                        "an STL vertex needs three coordinates");
            corner.insert(corner.end(), {x, y, z});
            if (corner.size() == 9)
              {
                triangles.push_back(
                  {dealii::Point<3>(corner[0], corner[1], corner[2]),
                   dealii::Point<3>(corner[3], corner[4], corner[5]),
                   dealii::Point<3>(corner[6], corner[7], corner[8])});
                corner.clear();
              }
          }
      return triangles;
    }
  } // namespace



  SurfaceShape::SurfaceShape(const std::string      &file,
                             const double            scale,
                             const dealii::Point<3> &offset,
                             const std::string      &parameter)
  {
    std::ifstream in(file);
    check_input(static_cast<bool>(in),
                parameter,
                "cannot open the shape file '" + file + "'");
    const std::string extension =
      file.size() > 4 ? file.substr(file.size() - 4) : "";
    std::string lower_extension = extension;
    std::transform(extension.begin(),
                   extension.end(),
                   lower_extension.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    check_input(lower_extension == ".obj" || lower_extension == ".stl",
                parameter,
                "'" + file + "': the shape file must end in .obj or .stl");
    triangles = lower_extension == ".obj" ? read_obj(in, parameter) :
                                            read_stl(file, parameter);
    check_input(!triangles.empty(),
                parameter,
                "'" + file + "' holds no triangles");

    // Closed: every edge (between coincident vertices) in exactly two
    // triangles.
    std::map<std::pair<std::array<double, 3>, std::array<double, 3>>, int>
         edges;
    auto key = [](const dealii::Point<3> &p) {
      return std::array<double, 3>{{p[0], p[1], p[2]}};
    };
    for (const auto &t : triangles)
      for (unsigned int e = 0; e < 3; ++e)
        {
          auto a = key(t[e]), b = key(t[(e + 1) % 3]);
          if (b < a)
            std::swap(a, b);
          ++edges[{a, b}];
        }
    for (const auto &[edge, count] : edges)
      check_input(count == 2,
                  parameter,
                  "'" + file + "' is not a closed surface: an edge at (" +
                    std::to_string(edge.first[0]) + ", " +
                    std::to_string(edge.first[1]) + ", " +
                    std::to_string(edge.first[2]) + ") belongs to " +
                    std::to_string(count) + " triangle(s), not 2");

    for (auto &t : triangles)
      for (auto &p : t)
        p = dealii::Point<3>(scale * p[0] + offset[0],
                             scale * p[1] + offset[1],
                             scale * p[2] + offset[2]);
    lower = upper = triangles[0][0];
    for (const auto &t : triangles)
      for (const auto &p : t)
        for (unsigned int d = 0; d < 3; ++d)
          {
            lower[d] = std::min(lower[d], p[d]);
            upper[d] = std::max(upper[d], p[d]);
          }
  }



  bool
  SurfaceShape::inside(const dealii::Point<3> &x) const
  {
    for (unsigned int d = 0; d < 3; ++d)
      if (x[d] < lower[d] || x[d] > upper[d])
        return false;
    double solid_angle = 0.;
    for (const auto &t : triangles)
      {
        const dealii::Tensor<1, 3> a = t[0] - x, b = t[1] - x, c = t[2] - x;
        const double               la = a.norm(), lb = b.norm(), lc = c.norm();
        const double numerator = a * dealii::cross_product_3d(b, c);
        const double denominator =
          la * lb * lc + (a * b) * lc + (a * c) * lb + (b * c) * la;
        solid_angle += 2. * std::atan2(numerator, denominator);
      }
    return std::abs(solid_angle) > 2. * M_PI;
  }



  double
  SurfaceShape::enclosed_volume() const
  {
    double volume = 0.;
    for (const auto &t : triangles)
      volume += t[0] * dealii::cross_product_3d(t[1] - t[0], t[2] - t[0]) / 6.;
    return std::abs(volume);
  }
} // namespace regolith::mesh

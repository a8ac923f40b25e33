// CGAL's SDF segmentation as a peer for meshseg's timing (issue 19).
//
// Usage: cgal_sdf MESH.off OUT.seg
//
// Reads a triangle mesh into a CGAL::Surface_mesh (the BGL reader, which keeps
// the file's face order and repairs nothing), runs
// CGAL::segmentation_via_sdf_values with CGAL's default parameters (cone angle
// 2/3 pi, 25 rays, 5 clusters, smoothing lambda 0.26, segment ids rather than
// cluster ids) and writes one label per face, one per line, in face order: a
// Princeton Segmentation Benchmark `.seg` file.
//
// CGAL's Surface_mesh_segmentation package has no parallel code path: nothing
// here asks for one (no CGAL::Parallel_tag, no TBB), so it runs on one thread.
//
// The time of the segmentation call alone (reading and writing left out) is
// printed on stderr as "cgal_sdf: segmentation S s (N faces, K segments)".
//
// Build (see run.sh): g++ -O2 -DNDEBUG -std=c++17 cgal_sdf.cpp -lgmp -lmpfr

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/mesh_segmentation.h>

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Face = Mesh::Face_index;

static int fail(const std::string& message) {
  std::cerr << "cgal_sdf: " << message << '\n';
  return 1;
}

static int run(const std::string& in_path, const std::string& out_path) {
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(in_path, mesh)) {
    return fail("cannot read a polygon mesh from " + in_path);
  }
  if (mesh.number_of_faces() == 0) {
    return fail(in_path + " has no faces");
  }
  if (!CGAL::is_triangle_mesh(mesh)) {
    return fail(in_path + " is not a triangle mesh (SDF segmentation needs triangles)");
  }

  auto inserted = mesh.add_property_map<Face, std::size_t>("f:segment", 0);
  if (!inserted.second) {
    return fail("cannot add the face property map");
  }
  auto segment_ids = inserted.first;

  const auto start = std::chrono::steady_clock::now();
  // All defaults: cone angle 2/3 pi, 25 rays, 5 clusters, lambda 0.26,
  // output_cluster_ids = false (connected segments are numbered).
  const std::size_t segments = CGAL::segmentation_via_sdf_values(mesh, segment_ids);
  const auto stop = std::chrono::steady_clock::now();

  // Write to a temporary name and rename, so that a failed write never leaves
  // a truncated .seg under the requested name.
  const std::string tmp_path = out_path + ".tmp";
  {
    std::ofstream out(tmp_path);
    if (!out) {
      return fail("cannot open " + tmp_path + " for writing");
    }
    // Surface_mesh faces are numbered in the file's order after reading an
    // OFF file (no face was removed), so this is the file's face order.
    for (Face f : mesh.faces()) {
      out << segment_ids[f] << '\n';
    }
    out.flush();
    if (!out) {
      std::remove(tmp_path.c_str());
      return fail("cannot write " + tmp_path);
    }
  }
  if (std::rename(tmp_path.c_str(), out_path.c_str()) != 0) {
    std::remove(tmp_path.c_str());
    return fail("cannot rename " + tmp_path + " to " + out_path);
  }

  const double seconds = std::chrono::duration<double>(stop - start).count();
  std::fprintf(stderr, "cgal_sdf: segmentation %.3f s (%zu faces, %zu segments)\n", seconds,
               static_cast<std::size_t>(mesh.number_of_faces()), segments);
  return 0;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: " << (argc > 0 ? argv[0] : "cgal_sdf") << " MESH.off OUT.seg\n";
    return 2;
  }
  try {
    return run(argv[1], argv[2]);
  } catch (const std::exception& e) {
    return fail(std::string("error: ") + e.what());
  } catch (...) {
    return fail("unknown error");
  }
}

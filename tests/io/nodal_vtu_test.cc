// The nodal VTU writer against deal.II's DataOut (the path it replaced for
// the EP fields): read back with VTK, every cell has the same corners in the
// same order with the same field values; each node appears once per rank.
// Run on 1 and 2 ranks.
#include "solver/io/nodal_vtu.h"
#include "solver/io/parallel_vtu.h"

#include <deal.II/base/function.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>
#include <vtkCell.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <set>

namespace
{
  using Vector = dealii::TrilinosWrappers::MPI::Vector;

  vtkSmartPointer<vtkUnstructuredGrid>
  read(const std::string &path)
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader->GetOutput();
  }

  // A ghosted field interpolated from f.
  Vector
  field(const dealii::DoFHandler<3>                          &dofs,
        const std::function<double(const dealii::Point<3> &)> f)
  {
    const dealii::IndexSet relevant =
      dealii::DoFTools::extract_locally_relevant_dofs(dofs);
    Vector owned(dofs.locally_owned_dofs(), MPI_COMM_WORLD);
    dealii::VectorTools::interpolate(
      dofs, dealii::ScalarFunctionFromFunctionObject<3>(f), owned);
    Vector ghosted(dofs.locally_owned_dofs(), relevant, MPI_COMM_WORLD);
    ghosted = owned;
    return ghosted;
  }
} // namespace

TEST(NodalVtu,
     EveryCellHasDataOutsCornersAndValuesAndEachNodeIsWrittenOncePerRank)
{
  dealii::parallel::distributed::Triangulation<3> triangulation(MPI_COMM_WORLD);
  dealii::GridGenerator::subdivided_hyper_rectangle(triangulation,
                                                    {3, 2, 2},
                                                    dealii::Point<3>(0, 0, 0),
                                                    dealii::Point<3>(3,
                                                                     2,
                                                                     1.5));
  triangulation.refine_global(1);
  // Bent, so that a corner in the wrong place shows in the coordinates.
  dealii::GridTools::transform(
    [](const dealii::Point<3> &p) {
      return dealii::Point<3>(p[0] + 0.2 * p[1] * p[1],
                              p[1] + 0.1 * p[0] * p[2],
                              p[2]);
    },
    triangulation);
  dealii::DoFHandler<3> dofs(triangulation);
  dofs.distribute_dofs(dealii::FE_Q<3>(1));
  const Vector a =
    field(dofs, [](const auto &p) { return p[0] + 10 * p[1] + 100 * p[2]; });
  const Vector b = field(dofs, [](const auto &p) {
    return std::sin(p[0]) * std::cos(p[1]) + p[2];
  });

  const unsigned rank =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned n_ranks =
    dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const std::filesystem::path dir =
    std::filesystem::temp_directory_path() /
    ("heartloop_nodal_vtu_test_np" + std::to_string(n_ranks));
  if (rank == 0)
    std::filesystem::create_directories(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string nodal     = (dir / "nodal.vtu").string();
  const std::string reference = (dir / "data_out.vtu").string();

  solver::io::write_nodal_vtu(dofs, {{"a", &a}, {"b", &b}}, nodal);
  dealii::DataOut<3> data_out;
  data_out.attach_dof_handler(dofs);
  data_out.add_data_vector(a, "a");
  data_out.add_data_vector(b, "b");
  data_out.build_patches();
  solver::io::write_vtu_atomically(data_out, reference, MPI_COMM_WORLD);

  if (rank == 0)
    {
      EXPECT_FALSE(std::filesystem::exists(nodal + ".partial"));
      const auto mine   = read(nodal);
      const auto theirs = read(reference);
      ASSERT_EQ(mine->GetNumberOfCells(),
                triangulation.n_global_active_cells());
      ASSERT_EQ(theirs->GetNumberOfCells(), mine->GetNumberOfCells());
      for (const char *name : {"a", "b"})
        {
          ASSERT_NE(mine->GetPointData()->GetArray(name), nullptr) << name;
          ASSERT_NE(theirs->GetPointData()->GetArray(name), nullptr) << name;
        }
      unsigned n_differences = 0;
      for (vtkIdType c = 0; c < mine->GetNumberOfCells(); ++c)
        {
          vtkCell *cell           = mine->GetCell(c),
                  *reference_cell = theirs->GetCell(c);
          ASSERT_EQ(cell->GetCellType(), reference_cell->GetCellType());
          for (vtkIdType k = 0; k < 8; ++k)
            {
              const vtkIdType i = cell->GetPointId(k),
                              j = reference_cell->GetPointId(k);
              std::array<double, 3> p{}, q{};
              mine->GetPoint(i, p.data());
              theirs->GetPoint(j, q.data());
              n_differences += p != q;
              for (const char *name : {"a", "b"})
                n_differences +=
                  mine->GetPointData()->GetArray(name)->GetTuple1(i) !=
                  theirs->GetPointData()->GetArray(name)->GetTuple1(j);
            }
        }
      EXPECT_EQ(n_differences, 0u);

      // Each node once per rank: on one rank exactly the dofs; on more, the
      // interface nodes once for each rank that has cells there.
      std::set<std::array<double, 3>> distinct;
      for (vtkIdType i = 0; i < mine->GetNumberOfPoints(); ++i)
        {
          std::array<double, 3> p{};
          mine->GetPoint(i, p.data());
          distinct.insert(p);
        }
      EXPECT_EQ(distinct.size(), dofs.n_dofs());
      if (n_ranks == 1)
        EXPECT_EQ(mine->GetNumberOfPoints(), dofs.n_dofs());
      else
        EXPECT_LT(mine->GetNumberOfPoints(), 2 * dofs.n_dofs());
      EXPECT_EQ(theirs->GetNumberOfPoints(), 8 * mine->GetNumberOfCells());
      std::filesystem::remove_all(dir);
    }
}

TEST(NodalVtu, AFieldWithoutItsGhostsIsRefusedNamingTheFileAndTheField)
{
  dealii::parallel::distributed::Triangulation<3> triangulation(MPI_COMM_WORLD);
  dealii::GridGenerator::subdivided_hyper_rectangle(triangulation,
                                                    {4, 1, 1},
                                                    dealii::Point<3>(0, 0, 0),
                                                    dealii::Point<3>(4, 1, 1));
  dealii::DoFHandler<3> dofs(triangulation);
  dofs.distribute_dofs(dealii::FE_Q<3>(1));
  const unsigned n_ranks =
    dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  if (n_ranks == 1)
    GTEST_SKIP() << "every node is owned on one rank";
  const Vector      owned_only(dofs.locally_owned_dofs(), MPI_COMM_WORLD);
  const std::string path = (std::filesystem::temp_directory_path() /
                            "heartloop_nodal_vtu_unghosted.vtu")
                             .string();
  // Both ranks refuse (one of them lacks values at nodes of its cells).
  std::string message;
  try
    {
      solver::io::write_nodal_vtu(dofs, {{"u", &owned_only}}, path);
    }
  catch (const std::runtime_error &error)
    {
      message = error.what();
    }
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("the field u is not ghosted"), std::string::npos)
    << message;
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

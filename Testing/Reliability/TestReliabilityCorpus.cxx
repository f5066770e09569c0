// Every row of CorpusTable.txt on the VTK filters: the outcome (error naming the defect, or
// success with the required warning), an empty output on failure, and an untouched input.
#include "BadCorpus.h"
#include "ReliabilityTestUtilities.h"

#include <gtest/gtest.h>

#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

using namespace polycube_reliability;

namespace
{

std::string Stem(const std::string& input)
{
  return input.substr(0, input.find_last_of('.'));
}

std::vector<CorpusRow> FilterRows()
{
  std::vector<CorpusRow> rows;
  for (const CorpusRow& row : ReadCorpusTable(POLYCUBE_CORPUS_TABLE))
  {
    if (row.scope != "cli")
    {
      rows.push_back(row);
    }
  }
  return rows;
}

std::string RowName(const testing::TestParamInfo<CorpusRow>& info)
{
  std::string name = info.param.filter + "_" + Stem(info.param.input);
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

class CorpusTable : public testing::TestWithParam<CorpusRow>
{
};

} // namespace

namespace polycube_reliability
{
// Readable parameter in gtest's messages.
void PrintTo(const CorpusRow& row, std::ostream* os)
{
  *os << row.filter << " " << row.input << " -> " << row.status << " '" << row.expect << "'";
}
} // namespace polycube_reliability

TEST_P(CorpusTable, Outcome)
{
  const CorpusRow& row = GetParam();
  vtkSmartPointer<vtkPolyData> input = MakeCorpusCase(Stem(row.input));
  ASSERT_NE(input, nullptr);
  vtkSmartPointer<vtkAlgorithm> filter = MakeFilter(row.filter);
  ASSERT_NE(filter, nullptr) << "unknown filter " << row.filter;

  const InputFingerprint before = Fingerprint(input);
  const FilterRun run = RunFilter(filter, input);
  EXPECT_EQ(Fingerprint(input), before) << "the filter modified its input";

  if (row.status == 1)
  {
    EXPECT_TRUE(run.failed) << "expected the error '" << row.expect << "'";
    EXPECT_NE(run.errors.find(row.expect), std::string::npos) << "errors: " << run.errors;
    EXPECT_EQ(run.output->GetNumberOfCells(), 0) << "a failed filter must leave its output empty";
  }
  else
  {
    ASSERT_FALSE(run.failed) << run.errors;
    EXPECT_GT(run.output->GetNumberOfCells(), 0);
    EXPECT_NE(run.warnings.find(row.expect), std::string::npos) << "warnings: " << run.warnings;
    if (row.expect.empty())
    {
      EXPECT_EQ(run.warnings, "");
    }
    if (row.filter == "validate")
    {
      EXPECT_EQ(Field(run.output, "EnhancedValid"), row.status == 0 ? 1.0 : 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Rows, CorpusTable, testing::ValuesIn(FilterRows()), RowName);

// Every surface case the generator knows appears in the table (a case nobody checks is dead).
TEST(CorpusTable, CoversEveryCase)
{
  const std::vector<CorpusRow> rows = ReadCorpusTable(POLYCUBE_CORPUS_TABLE);
  for (const std::string& name : CorpusCaseNames())
  {
    const bool listed = std::any_of(
      rows.begin(), rows.end(), [&](const CorpusRow& r) { return r.scope != "cli" && Stem(r.input) == name; });
    EXPECT_TRUE(listed) << name << " has no filter row in the corpus table";
  }
}

// The fingerprint must see the kinds of change the filters could make.
TEST(CorpusTable, FingerprintDetectsChanges)
{
  vtkSmartPointer<vtkPolyData> cube = MakeCorpusCase("cube");
  const InputFingerprint base = Fingerprint(cube);
  EXPECT_EQ(Fingerprint(MakeCorpusCase("cube")).contentHash, base.contentHash);
  EXPECT_NE(Fingerprint(MakeCorpusCase("inverted")).contentHash, base.contentHash);
  EXPECT_NE(Fingerprint(MakeCorpusCase("labels_invalid_polycube")).contentHash, base.contentHash);
  EXPECT_NE(Fingerprint(MakeCorpusCase("coordinates_1e12")).contentHash, base.contentHash);
  cube->Modified();
  EXPECT_NE(Fingerprint(cube).mtime, base.mtime);
}

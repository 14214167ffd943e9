// A grasp database of one file (.gwdb.xml), as `db check` and a query read it: opened (the
// streaming reader, its header and its tree), checked, queried and an entry looked up.
#include "fuzz_support.h"

#include "model/database/database.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gw;
    fuzz::expectAnswer([&] {
        const model::Database db = model::Database::open(fuzz::asFile(data, size, "in.gwdb.xml"), 1 << 20);
        db.check();
        model::QueryOptions o;
        o.k = 3;
        db.query(std::vector<float>(std::size_t(db.dimensions()), 0.25f), o);
        db.find("pen");
    });
    return 0;
}

// The exchange formats' readers (docs/file-formats.md) for the bundled trident hand: MoveIt YAML,
// Simox XML, a DexGraspBench .npy (the pickle machine) and an SRDF, by the input's first byte.
#include "fuzz_support.h"

#include "model/bodies/hand.h"
#include "model/exchange/exchange.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gw;
    namespace ex = model::exchange;
    static const model::Hand hand = model::loadHand(GW_TRIDENT);
    static const ex::ExchangeHand eh{ &hand, std::nullopt, {} };
    if (size < 1)
        return 0;
    const std::uint8_t kind = data[0] % 4;
    static const char *names[] = { "in.yaml", "in.xml", "in.npy", "in.srdf" };
    const auto file = fuzz::asFile(data + 1, size - 1, names[kind]);
    fuzz::expectAnswer([&] {
        if (kind == 3)
            ex::loadSrdf(file);
        else
            ex::importGrasps(kind == 0 ? ex::Format::MoveIt
                    : kind == 1        ? ex::Format::Simox
                                       : ex::Format::DexGraspBench,
                file, eh);
    });
    return 0;
}

#include "pipeline/Pipeline.h"
#include "pipeline/Stages.h"

#include "common/Error.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <unistd.h>

namespace origamic {

void PipelineParams::validate() const
{
    if (!(card.widthMm >= 20 && card.widthMm <= 2000)) throw ParameterError("--card", "width must be 20..2000 mm");
    if (!(card.heightMm >= 20 && card.heightMm <= 2000)) throw ParameterError("--card", "height must be 20..2000 mm");
    if (!(card.pxPerMm >= 0.5 && card.pxPerMm <= 50)) throw ParameterError("--px-per-mm", "must be 0.5..50");
    shape.validate();
    layers.validate();
    layout.validate();
    if (maxRefinements < 0) throw ParameterError("--max-refinements", "must not be negative");
    refinement.validate();
}

void refineUntilRigid(LayerSet layers, const PipelineParams& params, CardResult& result, std::atomic<int>* layersToBeat)
{
    RefinementParams refinement = params.refinement;
    refinement.maxRounds = params.maxRefinements;
    const std::function<bool()> cancelled = params.cancelled;
    const ModelDepth model{&result.projection.distanceMm, &result.projection.coverage};
    RefinementResult r = refine(std::move(layers), params.layers, params.layout, refinement, cancelled, layersToBeat,
                                result.projection.distanceMm.empty() || !refinement.byModelDepth ? ModelDepth{} : model);
    result.cancelled = r.cancelled;
    result.layout = std::move(r.layout);
    result.stability = std::move(r.stability);
    result.initialStability = std::move(r.initialStability);
    result.refinementLog = std::move(r.log);
    result.holds = std::move(r.holds);
    result.failure = std::move(r.failure);
}

double depthAgreement(const SheetLayout& layout, const ProjectionMaps& projection)
{
    return depthAgreementOf(layout, projection.distanceMm, projection.coverage);
}

std::uint64_t pipelineMemoryBytes(const CardSpec& card)
{
    const double pixels = std::max(0.0, std::round(card.widthMm * card.pxPerMm))
                        * std::max(0.0, std::round(card.backdropHeightMm() * card.pxPerMm));
    return static_cast<std::uint64_t>(std::min(pixels * pipelineBytesPerPixel, 1e19));
}

std::uint64_t physicalMemoryBytes()
{
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    return pages > 0 && pageSize > 0 ? std::uint64_t(pages) * std::uint64_t(pageSize) : 0;
}

void checkCardFitsInMemory(const CardSpec& card, std::uint64_t availableBytes)
{
    if (availableBytes == 0) availableBytes = physicalMemoryBytes();
    const std::uint64_t needed = pipelineMemoryBytes(card);
    if (availableBytes == 0 || needed <= availableBytes) return;
    const auto gib = [](std::uint64_t bytes) {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f GiB", static_cast<double>(bytes) / double(1ull << 30));
        return std::string(text);
    };
    char what[96];
    std::snprintf(what, sizeof what, "a %g x %g mm card at %g px/mm (%d x %d pixels)", card.widthMm, card.heightMm,
                  card.pxPerMm, card.viewWidthPx(), card.viewHeightPx());
    throw ParameterError("--px-per-mm", std::string(what) + " needs about " + gib(needed) + " of memory; this machine has "
                                            + gib(availableBytes) + ": lower the resolution or the card size");
}

CardResult generateCard(const Scene& scene, const PipelineParams& params)
{
    params.validate();
    checkCardFitsInMemory(params.card);
    CardResult result;
    if (stopIfCancelled(params, result)) return result;
    runProjectionStage(scene, params, result);
    if (stopIfCancelled(params, result)) return result;
    runShapeAndLayoutStages(params, result);
    return result;
}

bool stopIfCancelled(const PipelineParams& params, CardResult& result)
{
    if (!params.cancelled || !params.cancelled()) return false;
    result.cancelled = true;
    result.failure = "cancelled";
    return true;
}

} // namespace origamic

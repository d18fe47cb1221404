// The decision routes: plans and goal results.

#include "sceam/server/api_routes.hpp"
#include "sceam/server/json_reader.hpp"
#include "sceam/server/plan_codec.hpp"

namespace sceam::server {
namespace {

nlohmann::json EncodeGoalResultView(const GoalResultView& view) {
  return {{"goal_id", view.goal_id},
          {"outcome", view.outcome},
          {"known", view.known},
          {"revision", view.revision},
          {"failed_goals", view.failed_goals},
          {"reached_goals", view.reached_goals}};
}

}  // namespace

void AddDecisionRoutes(RouteTable& routes, ApiServices& services) {
  SessionStore& store = services.store;

  routes.Add("POST", "/v1/sessions/{id}/plan", Access::kWrite, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    const PlanRequest request = DecodePlanRequest(context.JsonText(true));
    context.Json(200, EncodeIssuedPlan(*session->Decide(request)));
  });

  routes.Add("POST", "/v1/sessions/{id}/goals/{goal_id}/result", Access::kWrite,
             [&](RequestContext& context) {
               const auto session = store.Find(context.PathParam(1));
               const nlohmann::json body = ParseJsonBody(context.JsonText());
               const GoalResult result =
                   DecodeGoalResult(context.PathParam(2), JsonReader(body, ""));
               context.Json(200, EncodeGoalResultView(session->ReportGoal(result)));
             });
}

}  // namespace sceam::server

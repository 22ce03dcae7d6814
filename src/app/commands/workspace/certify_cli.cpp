// `hexaglide certify [--max-angle RAD | --find-limit] [--region ...] [--min-bar-angle RAD]`.
#include <string>
#include <vector>

#include "commands/flags.hpp"
#include "commands/workspace/certify.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

Command setup_certify(const AddSubcommand& add_subcommand) {
  struct Flags {
    TextFlag max_angle, tolerance, region, min_bar_angle, max_boxes, time_limit, threads;
    bool find_limit = false;
  };
  auto f = std::make_shared<Flags>();
  const LimitOptions defaults;
  CLI::App* sub = add_subcommand("certify",
                                 "Proves that no direct singularity (det(Phi_q) = 0) exists in the workspace with the "
                                 "rotation angle within --max-angle, or finds a pose of the other sign (interval "
                                 "branch and bound); --find-limit bisects on the angle. Writes certify.png");
  add_text_flag(
      sub, "--max-angle", f->max_angle,
      "The rotation-angle limit (about any axis), in (0, pi); default " + typed_angle(defaults.certify.max_angle),
      "RAD");
  CLI::Option* find = add_switch(sub, "--find-limit", f->find_limit,
                                 "Bisect on the limit: the largest angle certified and the smallest witness angle");
  excludes(find, f->max_angle.option);
  add_text_flag(sub, "--tolerance", f->tolerance,
                "With --find-limit, the width of the interval wanted; default " + typed_angle(defaults.tolerance),
                "RAD");
  needs(f->tolerance.option, find);
  add_text_flag(sub, "--region", f->region,
                "The positions of the platform centre examined (mm); default the base hexagon's box",
                "XMIN,XMAX,YMIN,YMAX");
  add_text_flag(sub, "--min-bar-angle", f->min_bar_angle,
                "Only poses where every bar is at least this far from horizontal, in [0, pi/2); default " +
                    typed_angle(defaults.certify.min_bar_angle),
                "RAD");
  add_text_flag(sub, "--max-boxes", f->max_boxes, "Budget: boxes examined at most (over all steps of --find-limit)",
                "N");
  add_text_flag(
      sub, "--time-limit", f->time_limit,
      "Budget: seconds at most (over all steps of --find-limit); default " + typed_number(defaults.certify.time_limit),
      "S");
  add_text_flag(sub, "--threads", f->threads,
                "Worker threads, 0 for one per core; default " + std::to_string(defaults.certify.threads), "N");
  return {sub, [f](Context& ctx) {
            CertifyCommandOptions o;
            CertifyOptions& c = o.limit.certify;
            o.find_limit = f->find_limit;
            c.max_angle = number_flag(f->max_angle, c.max_angle);
            o.limit.tolerance = number_flag(f->tolerance, o.limit.tolerance);
            c.min_bar_angle = number_flag(f->min_bar_angle, c.min_bar_angle);
            if (f->region.given()) {
              const std::vector<double> v = parsed(f->region, [](std::string_view t) { return parse_vector(t, 4); });
              c.region = CertifyRegion{{v[0], v[1]}, {v[2], v[3]}};
            }
            c.max_boxes = whole_flag(f->max_boxes, c.max_boxes);
            c.time_limit = number_flag(f->time_limit, c.time_limit);
            c.threads = int_flag(f->threads, c.threads);
            return run_certify(o, ctx);
          }};
}

}  // namespace hexaglide::app

// Placeholder translation unit until the planners land (the library needs one source).
namespace selfsim::planners_detail {
int planners_version() { return 1; }
}  // namespace selfsim::planners_detail

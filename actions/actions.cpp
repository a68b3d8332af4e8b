// Placeholder translation unit until the actions land (the library needs one source).
namespace selfsim::actions_detail {
int actions_version() { return 1; }
}  // namespace selfsim::actions_detail

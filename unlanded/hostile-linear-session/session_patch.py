def sub(p, old, new, count=1):
    s=open(p).read()
    assert old in s, (p, old[:70])
    s=s.replace(old,new,count)
    open(p,'w').write(s)
p='core/annotation/session_file.cpp'
sub(p,'''            {"skeleton_path", path_relative_to(o.skeleton_path, base)},''','''            {"skeleton_path", path_to_json(path_relative_to(o.skeleton_path, base))},''')
sub(p,'''  o.skeleton_path = path_resolved_from(jf::optional_string(j, "skeleton_path", path), base);''','''  o.skeleton_path = path_resolved_from(optional_path(j, "skeleton_path", path), base);''')
sub(p,'''  j["inputs"] = {{"music", path_relative_to(s.music_path, base)},
                 {"motion", path_relative_to(s.motion_path, base)},''','''  j["inputs"] = {{"music", path_to_json(path_relative_to(s.music_path, base))},
                 {"motion", path_to_json(path_relative_to(s.motion_path, base))},''')
sub(p,'''  if (s.recovery_of) j["recovery_of"] = *s.recovery_of;
  return j.dump(2) + "\\n";''','''  if (s.recovery_of) j["recovery_of"] = path_to_json(*s.recovery_of);
  // Paths are escaped above and every other string was read as UTF-8: this never fails a save.
  return json_text(j) + "\\n";''')
sub(p,'''      s.music_path = path_resolved_from(jf::optional_string(*inputs, "music", "inputs"), base);
      s.motion_path = path_resolved_from(jf::optional_string(*inputs, "motion", "inputs"), base);''','''      s.music_path = path_resolved_from(optional_path(*inputs, "music", "inputs"), base);
      s.motion_path = path_resolved_from(optional_path(*inputs, "motion", "inputs"), base);''')
sub(p,'''    if (const json* r = jf::find(j, "recovery_of")) {
      if (!r->is_string()) jf::fail("recovery_of", "expected a string");
      s.recovery_of = r->get<std::string>();
    }''','''    if (const json* r = jf::find(j, "recovery_of")) s.recovery_of = path_from_json(*r, "recovery_of");''')
sub(p,'''json motion_import_to_json(''','''// A path member (common/path_json.h: a string, or {"percent_encoded": ...}); "" when absent.
std::string optional_path(const json& j, const std::string& key, const std::string& path) {
  const json* v = jf::find(j, key);
  return v ? path_from_json(*v, jf::join(path, key)) : std::string();
}

json motion_import_to_json(''')
s=open(p).read()
if '#include "common/path_json.h"' not in s:
    sub(p,'''#include "common/file_error.h"
''','''#include "common/file_error.h"
#include "common/path_json.h"
''')
p='core/annotation/annotation_json.cpp'
sub(p,'''    j["reference"] = {{"source_path", d.reference->source_path},''','''    j["reference"] = {{"source_path", path_to_json(d.reference->source_path)},''')
sub(p,'''    ref.source_path = jf::optional_string(*r, "source_path", path);''','''    if (const json* source = jf::find(*r, "source_path"))
      ref.source_path = path_from_json(*source, path + ".source_path");''')
sub(p,'''#include "annotation/json_fields.h"''','''#include "annotation/json_fields.h"
#include "common/path_json.h"''')

// Checks of a URDF's XML document before urdfdom reads it: counts of links and joints, numbers.
#pragma once

#include <string>

class TiXmlDocument;

namespace selfsim {

/// Refuses a URDF document (parsed by TinyXML from `text`, read from `path`) whose robot has more
/// than kMaxRobotLinks links or joints, or any number urdfdom would read (`<origin xyz>`,
/// `<limit velocity>`, `<cylinder radius>`, ...) that is not a decimal as `parse_decimal` reads
/// them (hex, `inf`, `nan`, `1e400`, trailing text): an InputError at the attribute's line and
/// column, naming the link or joint, the element and the attribute.
void check_urdf_document(const std::string& path, const std::string& text,
                         const TiXmlDocument& document);

}  // namespace selfsim

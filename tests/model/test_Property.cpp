// Reflective properties and the component registry: what a reader/writer uses.
#include <doctest/doctest.h>

#include <cmath>

#include "model/ComponentRegistry.h"
#include "model/Model.h"

using namespace sinew::model;

TEST_CASE("Property: text round trip for every value kind") {
  Body body;
  Property& mass = body.updProperty("mass");
  CHECK(mass.getKind() == PropertyKind::Double);
  CHECK_FALSE(mass.isSet());
  mass.fromText("  1.86 ");
  CHECK(mass.getDouble() == 1.86);
  CHECK(mass.isSet());
  CHECK(mass.toText() == "1.86");

  Property& inertia = body.updProperty("inertia");
  inertia.fromText("1 2 3 0.1 -0.2 0.3");
  CHECK(inertia.getVec6()[4] == -0.2);
  CHECK_THROWS_WITH(inertia.fromText("1 2 3"),
                    doctest::Contains("property 'inertia': cannot read '1 2 3' as Vec6; got 3 numbers, expected 6"));
  CHECK_THROWS_WITH(mass.fromText("abc"), "property 'mass': cannot read 'abc' as double");

  Coordinate c("knee");
  Property& range = c.updProperty("range");
  range.fromText(" -Inf infinity");
  CHECK(std::isinf(range.getDoubleList()[0]));
  CHECK(range.getDoubleList()[0] < 0);
  CHECK(range.toText() == "-Inf Inf");
  CHECK_THROWS_WITH(range.fromText("1 2 3"), "property 'range': got 3 values, expected 2");
  Property& clamped = c.updProperty("clamped");
  clamped.fromText("true");
  CHECK(clamped.getBool());
  CHECK(clamped.toText() == "true");
  CHECK_THROWS_WITH(clamped.fromText("maybe"), doctest::Contains("cannot read 'maybe' as bool"));

  TransformAxis axis;
  Property& names = axis.updProperty("coordinates");
  names.fromText("  knee_angle_r  hip_flexion ");
  CHECK(names.getStringList() == std::vector<std::string>{"knee_angle_r", "hip_flexion"});
  CHECK(names.toText() == "knee_angle_r hip_flexion");

  GCVSpline spline;
  Property& order = spline.updProperty("half_order");
  order.fromText("5");
  CHECK(order.getInt() == 5);
  CHECK_THROWS_WITH(order.fromText("5.5"), "property 'half_order': cannot read '5.5' as int");
}

TEST_CASE("Property: defaults match OpenSim and isDefault/resetToDefault") {
  Coordinate c("q");
  CHECK(c.getProperty("range").getDoubleList() == std::vector<double>{-10, 10});
  CHECK(c.getProperty("default_value").isDefault());
  c.setDefaultValue(0.5);
  CHECK_FALSE(c.getProperty("default_value").isDefault());
  c.updProperty("default_value").resetToDefault();
  CHECK(c.getDefaultValue() == 0.0);
  CHECK_FALSE(c.getProperty("default_value").isSet());

  Model m;
  CHECK(m.getGravity().isApprox(Vec3(0, -9.80665, 0)));
  CHECK(m.getProperty("assembly_accuracy").getDouble() == 1e-9);
  CHECK(m.getProperty("bodyset").getXmlForm() == XmlForm::Set);
  CHECK(m.getProperty("bodyset").getSetTypeName() == "BodySet");
  CHECK(m.getProperty("Ground").getXmlForm() == XmlForm::InlineObject);
  CHECK(m.getGround().getName() == "ground");
  CHECK(std::isnan(Body().getMass()));
  CHECK(CoordinateLimitForce().getProperty("damping").getDouble() == 0.001);
  CHECK(PointToPointSpring().getProperty("stiffness").getDouble() == 1.0);
  CHECK(StepFunction().getProperty("transition_end_time").getDouble() == 1.01);
  CHECK(CustomJoint().getSpatialTransform().getAxis(4).getAxis().isApprox(Vec3::UnitY()));
  CHECK(CustomJoint().getSpatialTransform().getProperty("rotation2").getXmlForm() == XmlForm::NamedObject);
  CHECK(TransformAxis().getProperty("function").getXmlForm() == XmlForm::NamedObject);
  CHECK(PrescribedForce().getProperty("forceFunctions").getSetTypeName() == "FunctionSet");
}

TEST_CASE("Property: object and list kinds check categories and copy deeply") {
  Coordinate c("q");
  Property& f = c.updProperty("prescribed_function");
  CHECK_FALSE(f.hasObject());
  CHECK_THROWS_WITH(f.setObject(std::make_unique<Body>()),
                    doctest::Contains("property 'prescribed_function' holds a Function; got Body (unnamed)"));
  f.setObject(std::make_unique<Sine>(2.0));
  Coordinate copy = c;
  static_cast<Sine&>(copy.updProperty("prescribed_function").updObject()).updProperty("amplitude").setDouble(5);
  CHECK(c.getPrescribedFunction().getProperty("amplitude").getDouble() == 2.0);

  PinJoint joint("pin", "/ground", "/bodyset/b");
  Property& coordinates = joint.updProperty("coordinates");
  CHECK(coordinates.getListSize() == 1);
  CHECK(coordinates.getListItem(0).getName() == "pin_coord_0");
  CHECK_THROWS_WITH(coordinates.appendToList(std::make_unique<Marker>()),
                    doctest::Contains("property 'coordinates' holds a Coordinate; got Marker"));
  CHECK_THROWS_WITH(Body().getProperty("masss"),
                    "Body (unnamed) has no property 'masss'; its properties: FrameGeometry, attached_geometry, "
                    "mass, mass_center, inertia");
  CHECK_THROWS_WITH(Body().getProperty("mass").getString(), doctest::Contains("'mass' is a double, not a string"));
}

TEST_CASE("ComponentRegistry: every built-in type, plug-ins, unknown types") {
  const ComponentRegistry registry = ComponentRegistry::standard();
  for (const std::string& type : registry.getTypeNames()) {
    auto c = registry.create(type);
    CHECK(c->typeName() == type);
    auto copy = c->clone();
    CHECK(copy->typeName() == type);
    CHECK(copy->getNumProperties() == c->getNumProperties());
  }
  for (const char* type : {"PinJoint", "CustomJoint", "Body", "SimmSpline", "BushingForce", "CoordinateActuator",
                           "PointOnLineConstraint", "Mesh", "Marker", "ExternalForce", "EllipsoidJoint"})
    CHECK(registry.contains(type));
  CHECK(registry.create("PinJoint")->isA("Joint"));
  CHECK(registry.create("CoordinateActuator")->isA("Force"));
  CHECK(registry.create("CoordinateActuator")->isA("Actuator"));
  CHECK(registry.create("Body")->isA("Frame"));
  // A blank joint from the registry has no coordinates: a reader fills them.
  CHECK(static_cast<Joint&>(*registry.create("PinJoint")).getNumCoordinates() == 0);
  CHECK_THROWS_WITH(registry.create("Millard2012EquilibriumMuscle"), doctest::Contains("unknown component type 'Millard2012EquilibriumMuscle'; known types: "));
  CHECK(registry.tryCreate("Nope") == nullptr);

  struct MySpring final : ComponentBase<MySpring, Force> {
    MySpring() : ComponentBase(std::string()) { addProperty(Property::makeDouble("k", 3.0)); }
    const char* typeName() const override { return "MySpring"; }
    void addToSystem(BuildContext&) const override {}
  };
  ComponentRegistry extended = registry;
  extended.add<MySpring>();
  CHECK(extended.create("MySpring")->getProperty("k").getDouble() == 3.0);
  CHECK_FALSE(registry.contains("MySpring"));
  CHECK_THROWS_WITH(extended.add<MySpring>(), doctest::Contains("type 'MySpring' is already registered"));
  CHECK_THROWS_WITH(extended.add("Other", [] { return std::make_unique<MySpring>(); }),
                    doctest::Contains("the factory for 'Other' makes a 'MySpring'"));
}

TEST_CASE("Model: the sets are reachable generically and unknown XML is kept") {
  Model m("m");
  m.addBody(std::make_unique<Body>("b", 1.0, Vec3::Zero(), sinew::Inertia(1, 1, 1)));
  Property& bodies = m.updSet("bodyset");
  CHECK(bodies.getListSize() == 1);
  CHECK(bodies.getListItem(0).getName() == "b");
  m.updExtraXml().push_back("<ControllerSet name=\"controllerset\"><objects/></ControllerSet>");
  bodies.updExtraXml().push_back("<groups/>");
  Model copy = m;
  CHECK(copy.getExtraXml().size() == 1);
  CHECK(copy.getSet("bodyset").getExtraXml().front() == "<groups/>");
}

//! The RSL type model: base types, arrays, and the uniform/varying storage class, with the implicit conversions
//! the language allows.

use std::fmt;

/// The base types of classic RSL plus the RSL 2.0 `shader` handle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum BaseType {
    Float,
    Point,
    Vector,
    Normal,
    Color,
    Matrix,
    String,
    Void,
    /// RSL 2.0 shader object handle (semantics out of scope; parsed and typed opaquely).
    Shader,
    /// The type of an expression that already has an error; converts to and from everything silently.
    Error,
}

impl BaseType {
    /// `point`, `vector` and `normal`: three floats that transform differently.
    pub fn is_triple(self) -> bool {
        matches!(self, BaseType::Point | BaseType::Vector | BaseType::Normal)
    }

    /// Types arithmetic operators accept.
    pub fn is_numeric(self) -> bool {
        matches!(
            self,
            BaseType::Float
                | BaseType::Point
                | BaseType::Vector
                | BaseType::Normal
                | BaseType::Color
                | BaseType::Matrix
        )
    }

    pub fn name(self) -> &'static str {
        match self {
            BaseType::Float => "float",
            BaseType::Point => "point",
            BaseType::Vector => "vector",
            BaseType::Normal => "normal",
            BaseType::Color => "color",
            BaseType::Matrix => "matrix",
            BaseType::String => "string",
            BaseType::Void => "void",
            BaseType::Shader => "shader",
            BaseType::Error => "{error}",
        }
    }

    pub fn from_name(name: &str) -> Option<BaseType> {
        Some(match name {
            "float" => BaseType::Float,
            "point" => BaseType::Point,
            "vector" => BaseType::Vector,
            "normal" => BaseType::Normal,
            "color" => BaseType::Color,
            "matrix" => BaseType::Matrix,
            "string" => BaseType::String,
            "void" => BaseType::Void,
            "shader" => BaseType::Shader,
            _ => return None,
        })
    }
}

/// The length of an array type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ArrayLen {
    Fixed(u32),
    /// `float a[]`: a shader parameter or formal whose length comes from the caller, or an RSL 2.0 resizable array.
    Open,
}

/// A value type: a base type, optionally an array of it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Type {
    pub base: BaseType,
    pub array: Option<ArrayLen>,
}

impl Type {
    pub const FLOAT: Type = Type::scalar(BaseType::Float);
    pub const POINT: Type = Type::scalar(BaseType::Point);
    pub const VECTOR: Type = Type::scalar(BaseType::Vector);
    pub const NORMAL: Type = Type::scalar(BaseType::Normal);
    pub const COLOR: Type = Type::scalar(BaseType::Color);
    pub const MATRIX: Type = Type::scalar(BaseType::Matrix);
    pub const STRING: Type = Type::scalar(BaseType::String);
    pub const VOID: Type = Type::scalar(BaseType::Void);
    pub const ERROR: Type = Type::scalar(BaseType::Error);

    pub const fn scalar(base: BaseType) -> Type {
        Type { base, array: None }
    }

    pub const fn array_of(base: BaseType, len: ArrayLen) -> Type {
        Type { base, array: Some(len) }
    }

    pub fn is_array(self) -> bool {
        self.array.is_some()
    }

    pub fn is_error(self) -> bool {
        self.base == BaseType::Error
    }

    /// The element type of an array (or the type itself).
    pub fn element(self) -> Type {
        Type::scalar(self.base)
    }

    /// How many image channels an output of this type takes in the deep framebuffer: 1 for a float, 3 for a
    /// point, vector, normal or color, 16 for a matrix; 0 (not stored) for arrays, strings and the rest. The
    /// renderer's cache layout and the editor's hovers both count with it.
    pub fn image_channels(self) -> usize {
        match self.base {
            _ if self.is_array() => 0,
            BaseType::Float => 1,
            BaseType::Matrix => 16,
            b if b.is_triple() || b == BaseType::Color => 3,
            _ => 0,
        }
    }
}

impl fmt::Display for Type {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.array {
            None => f.write_str(self.base.name()),
            Some(ArrayLen::Fixed(n)) => write!(f, "{}[{n}]", self.base.name()),
            Some(ArrayLen::Open) => write!(f, "{}[]", self.base.name()),
        }
    }
}

/// Storage class: `uniform` values are one per shading batch, `varying` ones one per point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Detail {
    Uniform,
    Varying,
}

impl Detail {
    pub fn join(self, other: Detail) -> Detail {
        self.max(other)
    }
}

/// The kinds of shader a file can define (RI Spec 3.2 §9), plus RSL 2.0 shader classes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ShaderKind {
    Surface,
    Light,
    Displacement,
    Volume,
    Imager,
    /// RSL 2.0 `class` shader: parsed and listed; its semantics are out of scope.
    Class,
}

impl ShaderKind {
    pub fn name(self) -> &'static str {
        match self {
            ShaderKind::Surface => "surface",
            ShaderKind::Light => "light",
            ShaderKind::Displacement => "displacement",
            ShaderKind::Volume => "volume",
            ShaderKind::Imager => "imager",
            ShaderKind::Class => "class",
        }
    }

    pub fn from_name(name: &str) -> Option<ShaderKind> {
        Some(match name {
            "surface" => ShaderKind::Surface,
            "light" => ShaderKind::Light,
            "displacement" => ShaderKind::Displacement,
            "volume" => ShaderKind::Volume,
            "imager" => ShaderKind::Imager,
            "class" => ShaderKind::Class,
            _ => return None,
        })
    }
}

/// How a value of type `from` may become a value of type `to` without an explicit cast.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Coercion {
    /// Same type: no cast node.
    Identity,
    /// An implicit conversion the type checker makes explicit as a cast node.
    Implicit,
    /// Not allowed.
    Incompatible,
}

/// The implicit conversions of RSL (RI Spec 3.2 §11 and the PRMan-era practice compilers accept):
/// float → any of point/vector/normal/color/matrix (promotion), point/vector/normal among themselves.
pub fn coercion(from: Type, to: Type) -> Coercion {
    if from == to {
        return Coercion::Identity;
    }
    if from.is_error() || to.is_error() {
        return Coercion::Identity;
    }
    match (from.array, to.array) {
        (None, None) => {}
        // An array of known length passes where an open array is expected.
        (Some(_), Some(ArrayLen::Open)) if from.base == to.base => return Coercion::Identity,
        (Some(ArrayLen::Open), Some(_)) if from.base == to.base => return Coercion::Identity,
        _ => return Coercion::Incompatible,
    }
    use BaseType::*;
    match (from.base, to.base) {
        (Float, Point | Vector | Normal | Color | Matrix) => Coercion::Implicit,
        (a, b) if a.is_triple() && b.is_triple() => Coercion::Implicit,
        _ => Coercion::Incompatible,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_follow_the_spec() {
        assert_eq!(coercion(Type::FLOAT, Type::COLOR), Coercion::Implicit);
        assert_eq!(coercion(Type::POINT, Type::NORMAL), Coercion::Implicit);
        assert_eq!(coercion(Type::COLOR, Type::POINT), Coercion::Incompatible);
        assert_eq!(coercion(Type::COLOR, Type::FLOAT), Coercion::Incompatible);
        assert_eq!(coercion(Type::STRING, Type::FLOAT), Coercion::Incompatible);
        assert_eq!(
            coercion(
                Type::array_of(BaseType::Float, ArrayLen::Fixed(3)),
                Type::array_of(BaseType::Float, ArrayLen::Open)
            ),
            Coercion::Identity
        );
    }
}

//! RIB parameter values to interpreter values, typed by the shader's own parameter list: numbers become floats
//! or triples, point/vector/normal/matrix values given in a RIB are in the shader's space at instancing (RI Spec)
//! and are converted to current (camera) space here, once per instance.

use hir::{BaseType, Type};
use interp::{Lanes, Value};
use shadeops::{M44, matrix};
use smol_str::SmolStr;

/// Converts `param` to the type `ty` of the shader parameter it binds to; `None` with a message when the shapes
/// do not fit (the caller reports it with the RIB location).
pub fn rib_to_value(param: &rib::Param, ty: Type, shader_to_current: &M44) -> Result<Value, String> {
    let element = ty.element();
    let per = components(element.base);
    let len = match ty.array {
        Some(hir::ArrayLen::Fixed(n)) => Some(n as usize),
        Some(hir::ArrayLen::Open) => None,
        None => None,
    };
    if element.base == BaseType::String {
        let Some(strings) = param.value.strings() else {
            return Err(format!("parameter \"{}\" is a string in the shader; the RIB gives numbers", param.name));
        };
        let items: Vec<Value> = strings.iter().map(|s| Value::Str(Lanes::Uniform(s.clone()))).collect();
        return one_or_array(items, ty.is_array(), len, &param.name);
    }
    let numbers: Vec<f32> = match &param.value {
        rib::ParamValue::Float(v) => v.iter().map(|&x| x as f32).collect(),
        rib::ParamValue::Int(v) => v.iter().map(|&x| x as f32).collect(),
        rib::ParamValue::String(_) => {
            return Err(format!("parameter \"{}\" is a {} in the shader; the RIB gives strings", param.name, ty));
        }
    };
    if per == 0 || !numbers.len().is_multiple_of(per) || numbers.is_empty() {
        return Err(format!(
            "parameter \"{}\" is a {} in the shader ({} number(s) per value); the RIB gives {}",
            param.name,
            ty,
            per,
            numbers.len()
        ));
    }
    let items: Vec<Value> = numbers.chunks(per).map(|c| scalar(element.base, c, shader_to_current)).collect();
    one_or_array(items, ty.is_array(), len, &param.name)
}

fn one_or_array(mut items: Vec<Value>, is_array: bool, len: Option<usize>, name: &SmolStr) -> Result<Value, String> {
    if is_array {
        if let Some(n) = len
            && items.len() != n
        {
            return Err(format!(
                "parameter \"{name}\" is an array of {n} in the shader; the RIB gives {}",
                items.len()
            ));
        }
        return Ok(Value::Array(items));
    }
    if items.len() != 1 {
        return Err(format!("parameter \"{name}\" takes one value; the RIB gives {}", items.len()));
    }
    Ok(items.pop().expect("one item"))
}

fn components(base: BaseType) -> usize {
    match base {
        BaseType::Float => 1,
        BaseType::Point | BaseType::Vector | BaseType::Normal | BaseType::Color => 3,
        BaseType::Matrix => 16,
        _ => 0,
    }
}

fn scalar(base: BaseType, c: &[f32], to_current: &M44) -> Value {
    match base {
        BaseType::Float => Value::float(c[0]),
        BaseType::Color => Value::triple([c[0], c[1], c[2]]),
        BaseType::Point => Value::triple(matrix::transform_point(to_current, [c[0], c[1], c[2]])),
        BaseType::Vector => Value::triple(matrix::transform_vector(to_current, [c[0], c[1], c[2]])),
        BaseType::Normal => {
            let n = [c[0], c[1], c[2]];
            match matrix::inverse(to_current) {
                Ok(inv) => Value::triple(matrix::transform_normal_by_inverse(&inv, n)),
                Err(_) => Value::triple(n),
            }
        }
        BaseType::Matrix => {
            let m: M44 = std::array::from_fn(|i| c[i]);
            Value::Matrix(Lanes::Uniform(matrix::multiply(&m, to_current)))
        }
        _ => Value::Void,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn param(name: &str, ty: rib::BaseType, v: Vec<f64>) -> rib::Param {
        rib::Param {
            name: name.into(),
            ty: rib::ParamType::new(rib::Class::Uniform, ty),
            value: rib::ParamValue::Float(v),
        }
    }

    #[test]
    fn points_move_to_current_space_colors_do_not() {
        let to_current = matrix::translation([10.0, 0.0, 0.0]);
        let p = rib_to_value(&param("from", rib::BaseType::Point, vec![1.0, 2.0, 3.0]), Type::POINT, &to_current);
        assert_eq!(p.unwrap(), Value::triple([11.0, 2.0, 3.0]));
        let v = rib_to_value(&param("to", rib::BaseType::Vector, vec![1.0, 2.0, 3.0]), Type::VECTOR, &to_current);
        assert_eq!(v.unwrap(), Value::triple([1.0, 2.0, 3.0]));
        let c = rib_to_value(&param("c", rib::BaseType::Color, vec![0.5, 0.25, 1.0]), Type::COLOR, &to_current);
        assert_eq!(c.unwrap(), Value::triple([0.5, 0.25, 1.0]));
    }

    #[test]
    fn wrong_shapes_are_errors_with_the_counts() {
        let e = rib_to_value(&param("Kd", rib::BaseType::Float, vec![1.0, 2.0]), Type::FLOAT, &matrix::IDENTITY);
        assert_eq!(e.unwrap_err(), "parameter \"Kd\" takes one value; the RIB gives 2");
        let arr = Type::array_of(BaseType::Float, hir::ArrayLen::Fixed(3));
        let e = rib_to_value(&param("w", rib::BaseType::Float, vec![1.0, 2.0]), arr, &matrix::IDENTITY);
        assert!(e.unwrap_err().contains("array of 3"));
    }
}

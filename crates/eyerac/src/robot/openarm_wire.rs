//! The OpenArm nodes' pose message (`openarm/v1/PoseTarget`) in Arrow:
//! what the adapter sends the IK node and reads back from forward kinematics.

use arrow_array::{Array, ArrayRef, Float32Array, ListArray, StructArray};
use arrow_buffer::OffsetBuffer;
use arrow_schema::{DataType, Field, Fields};

use crate::schema::SchemaError;

/// The OpenArm nodes' pose message: one row `{pose: list<float32>}`
/// (`openarm/v1/PoseTarget`).
pub fn pose_to_arrow(pose: [f32; 8]) -> ArrayRef {
    let item = std::sync::Arc::new(Field::new_list_field(DataType::Float32, true));
    let list = ListArray::new(item, OffsetBuffer::from_lengths([pose.len()]), std::sync::Arc::new(Float32Array::from(pose.to_vec())), None);
    let fields = Fields::from(vec![Field::new("pose", list.data_type().clone(), true)]);
    std::sync::Arc::new(StructArray::new(fields, vec![std::sync::Arc::new(list)], None))
}

/// A forward-kinematics hand pose that is no pose.
pub(super) fn hand_pose_invalid(reason: String) -> SchemaError {
    SchemaError::Invalid { field: "pose".into(), reason }
}

/// Reads `[px, py, pz, qw, qx, qy, qz, gripper]` from `{pose: list<float32>}`
/// (or a flat float32 array, as the OpenArm nodes also accept).
pub fn pose_from_arrow(a: &dyn Array) -> Result<[f32; 8], SchemaError> {
    let values = if let Some(s) = a.as_any().downcast_ref::<StructArray>() {
        if s.len() != 1 {
            return Err(SchemaError::RowCount(s.len()));
        }
        let col = s.column_by_name("pose").ok_or_else(|| SchemaError::Missing("pose".into()))?;
        let list = col.as_any().downcast_ref::<ListArray>().ok_or_else(|| SchemaError::WrongType { field: "pose".into(), expected: "List<Float32>".into(), actual: col.data_type().to_string() })?;
        if list.is_null(0) {
            return Err(SchemaError::Null("pose".into()));
        }
        list.value(0)
    } else {
        std::sync::Arc::new(arrow_array::make_array(a.to_data()))
    };
    let f = values.as_any().downcast_ref::<Float32Array>().ok_or_else(|| SchemaError::WrongType { field: "pose".into(), expected: "Float32 values".into(), actual: values.data_type().to_string() })?;
    if f.len() != 8 || f.null_count() > 0 {
        return Err(hand_pose_invalid(format!("{} values ({} null), expected 8", f.len(), f.null_count())));
    }
    let mut out = [0f32; 8];
    out.iter_mut().zip(f.values().iter()).for_each(|(o, v)| *o = *v);
    Ok(out)
}

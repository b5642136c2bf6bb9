format: pipetool/scene-1
name: room_0037
cell: 0.1
room: [5.7, 7.4, 3.5]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.5]
- kind: column
  min: [0.0, 7.0, 0.0]
  max: [0.4, 7.4, 3.5]
- kind: column
  min: [0.0, 3.2, 0.0]
  max: [0.4, 3.6, 3.5]
- kind: column
  min: [5.3, 0.0, 0.0]
  max: [5.7, 0.4, 3.5]
- kind: column
  min: [5.3, 7.0, 0.0]
  max: [5.7, 7.4, 3.5]
- kind: column
  min: [5.3, 3.2, 0.0]
  max: [5.7, 3.6, 3.5]
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [5.7, 0.4, 3.5]
  role: main
- kind: beam
  min: [0.0, 7.0, 2.9]
  max: [5.7, 7.4, 3.5]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [0.4, 7.4, 3.5]
  role: main
- kind: beam
  min: [5.3, 0.0, 2.9]
  max: [5.7, 7.4, 3.5]
  role: main
- kind: beam
  min: [0.0, 3.2, 2.9]
  max: [5.7, 3.6, 3.5]
  role: main
- kind: beam
  min: [2.2, 0.0, 3.2]
  max: [2.5, 7.4, 3.5]
  role: secondary
pipes:
- id: p1
  start: [4.95, 0.0, 1.05]
  end: [5.7, 1.65, 2.75]
  diameter: 0.1

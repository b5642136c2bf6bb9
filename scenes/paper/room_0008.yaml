format: pipetool/scene-1
name: room_0008
cell: 0.1
room: [6.3, 5.3, 3.3]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.3]
- kind: column
  min: [0.0, 4.8, 0.0]
  max: [0.5, 5.3, 3.3]
- kind: column
  min: [5.8, 0.0, 0.0]
  max: [6.3, 0.5, 3.3]
- kind: column
  min: [5.8, 4.8, 0.0]
  max: [6.3, 5.3, 3.3]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [6.3, 0.3, 3.3]
  role: main
- kind: beam
  min: [0.0, 5.0, 2.7]
  max: [6.3, 5.3, 3.3]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.3, 5.3, 3.3]
  role: main
- kind: beam
  min: [6.0, 0.0, 2.7]
  max: [6.3, 5.3, 3.3]
  role: main
- kind: beam
  min: [3.0, 0.0, 3.0]
  max: [3.2, 5.3, 3.3]
  role: secondary
pipes:
- id: p1
  start: [0.85, 0.0, 2.05]
  end: [6.3, 4.45, 0.95]
  diameter: 0.1

format: pipetool/scene-1
name: room_0096
cell: 0.1
room: [6.7, 5.8, 3.7]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.7]
- kind: column
  min: [0.0, 5.2, 0.0]
  max: [0.6, 5.8, 3.7]
- kind: column
  min: [6.1, 0.0, 0.0]
  max: [6.7, 0.6, 3.7]
- kind: column
  min: [6.1, 5.2, 0.0]
  max: [6.7, 5.8, 3.7]
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [6.7, 0.3, 3.7]
  role: main
- kind: beam
  min: [0.0, 5.5, 2.9]
  max: [6.7, 5.8, 3.7]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [0.3, 5.8, 3.7]
  role: main
- kind: beam
  min: [6.4, 0.0, 2.9]
  max: [6.7, 5.8, 3.7]
  role: main
- kind: beam
  min: [0.0, 2.5, 3.2]
  max: [6.7, 2.7, 3.7]
  role: secondary
pipes:
- id: p1
  start: [2.65, 0.0, 1.35]
  end: [6.7, 0.95, 1.35]
  diameter: 0.1

format: pipetool/scene-1
name: room_0063
cell: 0.1
room: [5.6, 6.5, 3.3]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.3]
- kind: column
  min: [0.0, 6.0, 0.0]
  max: [0.5, 6.5, 3.3]
- kind: column
  min: [5.1, 0.0, 0.0]
  max: [5.6, 0.5, 3.3]
- kind: column
  min: [5.1, 6.0, 0.0]
  max: [5.6, 6.5, 3.3]
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [5.6, 0.3, 3.3]
  role: main
- kind: beam
  min: [0.0, 6.2, 2.6]
  max: [5.6, 6.5, 3.3]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [0.3, 6.5, 3.3]
  role: main
- kind: beam
  min: [5.3, 0.0, 2.6]
  max: [5.6, 6.5, 3.3]
  role: main
- kind: beam
  min: [0.0, 3.4, 2.8]
  max: [5.6, 3.6, 3.3]
  role: secondary
pipes:
- id: p1
  start: [0.0, 5.35, 0.95]
  end: [2.15, 6.5, 2.25]
  diameter: 0.1

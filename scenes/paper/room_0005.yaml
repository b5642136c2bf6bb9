format: pipetool/scene-1
name: room_0005
cell: 0.1
room: [5.2, 7.6, 4.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 4.0]
- kind: column
  min: [0.0, 7.1, 0.0]
  max: [0.5, 7.6, 4.0]
- kind: column
  min: [0.0, 3.7, 0.0]
  max: [0.5, 4.2, 4.0]
- kind: column
  min: [4.7, 0.0, 0.0]
  max: [5.2, 0.5, 4.0]
- kind: column
  min: [4.7, 7.1, 0.0]
  max: [5.2, 7.6, 4.0]
- kind: column
  min: [4.7, 3.7, 0.0]
  max: [5.2, 4.2, 4.0]
- kind: beam
  min: [0.0, 0.0, 3.3]
  max: [5.2, 0.4, 4.0]
  role: main
- kind: beam
  min: [0.0, 7.2, 3.3]
  max: [5.2, 7.6, 4.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.3]
  max: [0.4, 7.6, 4.0]
  role: main
- kind: beam
  min: [4.8, 0.0, 3.3]
  max: [5.2, 7.6, 4.0]
  role: main
- kind: beam
  min: [0.0, 3.7, 3.3]
  max: [5.2, 4.1, 4.0]
  role: main
- kind: beam
  min: [0.0, 3.1, 3.7]
  max: [5.2, 3.4, 4.0]
  role: secondary
pipes:
- id: p1
  start: [3.05, 0.0, 2.95]
  end: [5.2, 2.75, 2.05]
  diameter: 0.1
